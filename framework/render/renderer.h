#pragma once
// The ray caster (eqs. 3.10-3.14) behind one interface, with two backends that implement
// the same equations: OpenGL 4.5 through headless EGL, and a multi-threaded CPU reference.
//
// Per pixel: the ray of the camera (camera.h) is clipped to the clip box and sampled at
// t_k = t_near + (k + 1/2) * step; at each sample the intensity f is read trilinearly,
// (c, alpha) = strategy.classify(f, pos), the opacity is corrected for the step,
//   alpha' = 1 - (1 - alpha)^(step / reference_step),
// the colour is Blinn-Phong shaded with a head light and the normal -grad f / |grad f|
// (central differences, in mm), and composited front to back, eq. (3.10):
//   C_i = C_{i-1} + (1 - A_{i-1}) alpha' c,   A_i = A_{i-1} + (1 - A_{i-1}) alpha',
// stopping once A >= termination. The pixel is C + (1 - A) * background.
#include <memory>
#include <string>

#include "framework/render/camera.h"
#include "framework/render/classification.h"
#include "framework/render/image.h"
#include "framework/render/transfer_function.h"
#include "framework/volume/volume.h"

namespace stenomap::render {

struct RenderScene {
  Volume<float> intensity;  // HU
  TransferFunction1D tf;
  std::shared_ptr<const ClassificationStrategy> strategy;
};

// Blinn-Phong: c * (ambient + diffuse |N.L|) + specular |N.H|^shininess (L = H = -ray).
struct Shading {
  bool enabled = true;
  float ambient = 0.35f, diffuse = 0.65f, specular = 0.25f, shininess = 24.0f;
};

// The part of the volume rendered, as fractions of its extent per axis.
struct ClipBox {
  Vec3 lo{0, 0, 0}, hi{1, 1, 1};
};

struct ViewSettings {
  int width = 512, height = 512;
  Camera camera;
  ClipBox clip;
  Rgb background{0, 0, 0};
  Shading shading;
  float step_voxels = 0.5f;       // step in units of the smallest spacing
  float termination = 0.99f;      // early ray termination
};

// Derived per-frame quantities both backends use.
struct MarchParameters {
  float step_mm, alpha_exponent;  // alpha' = 1 - (1 - alpha)^alpha_exponent
  Vec3 extent, box_lo, box_hi;    // mm
};
MarchParameters march_parameters(const Geometry& g, const ViewSettings& view);

enum class Backend { Gl, Cpu };
Backend parse_backend(const std::string& text);  // "gl" | "cpu"; usage error otherwise
const char* to_string(Backend b);

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Uploads the volumes and builds the strategy's program; a usage error for a
  // strategy volume that does not match the intensity grid.
  virtual void load(const RenderScene& scene) = 0;
  virtual Image render(const ViewSettings& view) = 0;
  virtual std::string describe() const = 0;  // "OpenGL 4.5 (llvmpipe ...)" / "CPU, 2 threads"
};

// The GL backend throws a runtime error with one clear line when EGL or GL 4.5 is missing.
std::unique_ptr<Renderer> make_renderer(Backend backend);

// Checks a scene before rendering (finite intensities, strategy volumes on its grid).
void check_scene(const RenderScene& scene);

}  // namespace stenomap::render
