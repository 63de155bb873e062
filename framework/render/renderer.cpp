#include "framework/render/renderer.h"

#include <fmt/format.h>

#include <algorithm>

#include "framework/render/cpu_ray_caster.h"
#include "framework/render/gl_ray_caster.h"
#include "framework/util/error.h"

namespace stenomap::render {

MarchParameters march_parameters(const Geometry& g, const ViewSettings& view) {
  MarchParameters m;
  float reference = float(std::min({g.spacing[0], g.spacing[1], g.spacing[2]}));
  m.step_mm = view.step_voxels * reference;
  m.alpha_exponent = m.step_mm / reference;
  m.extent = volume_extent(g);
  for (int a = 0; a < 3; ++a) {
    m.box_lo[a] = std::clamp(view.clip.lo[a], 0.0f, 1.0f) * m.extent[a];
    m.box_hi[a] = std::clamp(view.clip.hi[a], 0.0f, 1.0f) * m.extent[a];
  }
  return m;
}

Backend parse_backend(const std::string& text) {
  if (text == "gl") return Backend::Gl;
  if (text == "cpu") return Backend::Cpu;
  throw usage_error("--backend", fmt::format("expected gl or cpu, found '{}'", text));
}

const char* to_string(Backend b) { return b == Backend::Gl ? "gl" : "cpu"; }

std::unique_ptr<Renderer> make_renderer(Backend backend) {
  if (backend == Backend::Gl) return std::make_unique<GlRayCaster>();
  return std::make_unique<CpuRayCaster>();
}

void check_scene(const RenderScene& scene) {
  if (scene.intensity.empty()) throw usage_error("render", "the intensity volume is empty");
  if (!scene.strategy) throw usage_error("render", "no classification strategy");
  require_finite(scene.intensity, "intensity volume");
  for (const auto& v : scene.strategy->volumes())
    if (v.voxels.geometry().size != scene.intensity.geometry().size)
      throw usage_error(v.sampler, fmt::format("expected a volume of {}x{}x{} voxels like the intensity volume, found {}",
                                               scene.intensity.nx(), scene.intensity.ny(), scene.intensity.nz(),
                                               v.voxels.geometry().describe()));
}

}  // namespace stenomap::render
