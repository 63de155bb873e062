#include "framework/render/cpu_ray_caster.h"

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <cmath>

#include "framework/render/ray_box.h"
#include "framework/render/texture_sampler.h"

namespace stenomap::render {
namespace {

class CpuSampleContext : public SampleContext {
 public:
  CpuSampleContext(const TransferFunctionTable& table, const std::vector<AuxiliaryVolume>& volumes) : table_(table) {
    for (const auto& v : volumes) samplers_.push_back({TextureSampler<uint8_t>(v.voxels, 1.0f / 255.0f), v.linear});
  }
  Rgba tf1d(float intensity) const override { return table_.lookup(intensity); }
  float sample(size_t index, const Vec3& pos) const override {
    const auto& [sampler, linear] = samplers_.at(index);
    return linear ? sampler.linear(pos) : sampler.nearest(pos);
  }

 private:
  const TransferFunctionTable& table_;
  std::vector<std::pair<TextureSampler<uint8_t>, bool>> samplers_;
};

// The shaded colour of a sample, Blinn-Phong with a head light (renderer.h).
Rgba shade(Rgba c, const TextureSampler<float>& f, const Vec3& pos, const Vec3& dir, const Geometry& g, const Shading& s) {
  if (!s.enabled) return c;
  Vec3 grad;
  for (int a = 0; a < 3; ++a) {
    Vec3 lo = pos, hi = pos;
    float d = 1.0f / float(g.size[a]);
    lo[a] -= d;
    hi[a] += d;
    grad[a] = (f.linear(hi) - f.linear(lo)) / float(2 * g.spacing[a]);
  }
  float len = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
  if (len < 1e-3f) return c;
  // N = -grad/|grad|, L = -dir: N.L = grad.dir / |grad|
  float ndl = std::abs((grad[0] * dir[0] + grad[1] * dir[1] + grad[2] * dir[2]) / len);
  float lit = s.ambient + s.diffuse * ndl, spec = s.specular * std::pow(ndl, s.shininess);
  return {c.r * lit + spec, c.g * lit + spec, c.b * lit + spec, c.a};
}

}  // namespace

void CpuRayCaster::load(const RenderScene& scene) {
  check_scene(scene);
  scene_ = scene;
  table_ = TransferFunctionTable::bake(scene.tf);
  volumes_ = scene.strategy->volumes();
}

Image CpuRayCaster::render(const ViewSettings& view) {
  const Geometry& g = scene_.intensity.geometry();
  const MarchParameters m = march_parameters(g, view);
  const RayFrame frame = ray_frame(view.camera, g, view.width, view.height);
  const TextureSampler<float> intensity(scene_.intensity, 1.0f);
  const CpuSampleContext ctx(table_, volumes_);
  const ClassificationStrategy& strategy = *scene_.strategy;
  Image image(view.width, view.height);
  tbb::parallel_for(0, view.height, [&](int y) {
    for (int x = 0; x < view.width; ++x) {
      float u = ((x + 0.5f) / view.width * 2 - 1) * frame.aspect, v = 1 - (y + 0.5f) / view.height * 2;
      Vec3 o, d;
      frame.ray(u, v, o, d);
      float r = 0, gg = 0, b = 0, a = 0;
      float t0, t1;
      if (intersect_box(o, d, m.box_lo, m.box_hi, t0, t1)) {
        for (float t = t0 + 0.5f * m.step_mm; t < t1 && a < view.termination; t += m.step_mm) {
          Vec3 pos{(o[0] + t * d[0]) / m.extent[0], (o[1] + t * d[1]) / m.extent[1], (o[2] + t * d[2]) / m.extent[2]};
          Rgba c = strategy.classify(intensity.linear(pos), pos, ctx);
          if (c.a <= 0) continue;
          c = shade(c, intensity, pos, d, g, view.shading);
          float alpha = 1 - std::pow(1 - std::min(c.a, 1.0f), m.alpha_exponent);
          float w = (1 - a) * alpha;
          r += w * c.r;
          gg += w * c.g;
          b += w * c.b;
          a += w;
        }
      }
      image.set(x, y, {r + (1 - a) * view.background.r, gg + (1 - a) * view.background.g, b + (1 - a) * view.background.b});
    }
  });
  return image;
}

std::string CpuRayCaster::describe() const {
  return fmt::format("CPU reference, {} threads", tbb::this_task_arena::max_concurrency());
}

}  // namespace stenomap::render
