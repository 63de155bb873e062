#pragma once
// The classification strategy: the one point where a transfer-function method extends
// the ray casters (the Inviwo "classify" extension point). The core samples the
// intensity volume, calls classify(intensity, pos) at every sample, and does the rest
// (opacity correction, shading, front-to-back compositing, early termination).
//
// A strategy states, once, what it needs and what it computes, for both backends:
//   volumes()   extra 8-bit volumes sampled at the same positions (GLSL: `uniform
//               sampler3D <sampler>;`, read as texture(<sampler>, pos).r in [0,1]),
//   uniforms()  extra constants (GLSL: `uniform float|vec2|vec3|vec4 <name>;`),
//   glsl()      GLSL 4.50 defining `vec4 classify(float intensity, vec3 pos)`, which may call
//               `vec4 tf1d(float intensity)` (the 1-D TF, eq. 3.11) and use the above,
//   classify()  the same function in C++ for the CPU reference, with ctx.tf1d() and
//               ctx.sample(i, pos) in place of tf1d() and texture(volumes()[i].sampler, pos).r.
// pos is the texture coordinate in [0,1]^3 (voxel centres at (i+0.5)/n); the returned
// colour is not premultiplied, alpha is the opacity per reference step.
// docs/rendering.md describes the interface with an example.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/registry/parameter.h"
#include "framework/render/camera.h"
#include "framework/render/transfer_function.h"
#include "framework/volume/volume.h"

namespace stenomap::render {

struct AuxiliaryVolume {
  std::string sampler;        // GLSL sampler name
  Volume<uint8_t> voxels;     // read as value / 255; same size as the intensity volume
  bool linear = true;         // trilinear (maps); false: nearest voxel (labels)
};

struct StrategyUniform {
  std::string name;
  std::vector<float> value;   // 1 to 4 components: float, vec2, vec3, vec4
};

// What classify() may use on the CPU, mirroring the GLSL environment.
class SampleContext {
 public:
  virtual ~SampleContext() = default;
  virtual Rgba tf1d(float intensity) const = 0;
  // Volume `index` of volumes() at texture coordinate pos, filtered as declared, in [0,1].
  virtual float sample(size_t index, const Vec3& pos) const = 0;
};

class ClassificationStrategy {
 public:
  virtual ~ClassificationStrategy() = default;
  virtual std::vector<AuxiliaryVolume> volumes() const { return {}; }
  virtual std::vector<StrategyUniform> uniforms() const { return {}; }
  virtual std::string glsl() const = 0;
  virtual Rgba classify(float intensity, const Vec3& pos, const SampleContext& ctx) const = 0;
};

// The volumes a strategy can be built from; which ones it needs is its own business
// (a usage error when one is missing).
struct ClassificationInputs {
  std::optional<Volume<float>> stenosis_map;  // [0,1], on the intensity grid
  std::optional<Volume<uint8_t>> selection;   // labels, 0 = not selected (Chapter 4)
};

// The factory type of PluginKind::TransferFunction plugins.
using TransferFunctionFactory =
    std::function<std::unique_ptr<ClassificationStrategy>(const ParamSet&, const ClassificationInputs&)>;

// Builds the registered strategy `name` with `assignments` ("key=value") applied.
std::unique_ptr<ClassificationStrategy> make_strategy(const std::string& name, const std::vector<std::string>& assignments,
                                                      const ClassificationInputs& inputs);

}  // namespace stenomap::render
