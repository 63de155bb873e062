#pragma once
// Helpers shared by the measure tests: building a registered measure from --set style
// assignments, synthetic volumes, and masks of voxels by their physical position.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "framework/registry/registry.h"
#include "methods/hessian/hessian_eigen.h"
#include "methods/measures/measure.h"

namespace stenomap::test {

inline Volume<float> run_measure(const std::string& name, const std::vector<std::string>& assignments,
                                 const Volume<float>& image, EigenFieldCache* cache = nullptr,
                                 ComputeBackend backend = ComputeBackend::Cpu) {
  const ParamSet p = Registry::instance().resolve(PluginKind::Measure, name, assignments);
  MeasureContext ctx;
  ctx.cache = cache;
  ctx.backend = backend;
  return make_measure(name, p)->run(image, ctx);
}

// A volume whose intensity is f(x, y, z) of the physical position (mm, origin 0).
inline Volume<float> field(std::array<int64_t, 3> size, double spacing, const std::function<double(double, double, double)>& f) {
  Geometry g;
  g.size = size;
  g.spacing = {spacing, spacing, spacing};
  Volume<float> v(g);
  for (int64_t z = 0; z < size[2]; ++z)
    for (int64_t y = 0; y < size[1]; ++y)
      for (int64_t x = 0; x < size[0]; ++x) v(x, y, z) = static_cast<float>(f(x * spacing, y * spacing, z * spacing));
  return v;
}

// A bright tube with a Gaussian cross-section (width s mm) along a curved centreline
// x = cx + a sin(2 pi z / period), y = cy, distance measured in the z = const plane.
inline Volume<float> curved_gaussian_tube(int64_t n, double spacing, double s, double amplitude_hu) {
  const double c = 0.5 * (n - 1) * spacing, a = 0.15 * n * spacing, period = n * spacing;
  return field({n, n, n}, spacing, [=](double x, double y, double z) {
    const double dx = x - (c + a * std::sin(2 * M_PI * z / period)), dy = y - c;
    return amplitude_hu * std::exp(-(dx * dx + dy * dy) / (2 * s * s));
  });
}

// Physical position (mm) of voxel index i of a grid with origin 0 and identity direction.
inline std::array<double, 3> position(const Geometry& g, size_t i) {
  const int64_t x = static_cast<int64_t>(i % g.size[0]), y = static_cast<int64_t>((i / g.size[0]) % g.size[1]),
                z = static_cast<int64_t>(i / (g.size[0] * g.size[1]));
  return {x * g.spacing[0], y * g.spacing[1], z * g.spacing[2]};
}

// Values of `v` at the voxels whose physical position satisfies `where`.
template <class T>
std::vector<float> values_where(const Volume<T>& v, const std::function<bool(const std::array<double, 3>&)>& where) {
  std::vector<float> out;
  for (size_t i = 0; i < v.voxels(); ++i)
    if (where(position(v.geometry(), i))) out.push_back(static_cast<float>(v[i]));
  return out;
}

inline float max_of(const std::vector<float>& v) {
  float m = -INFINITY;
  for (float x : v) m = std::max(m, x);
  return m;
}

inline size_t count_nonzero(const std::vector<float>& v) {
  size_t n = 0;
  for (float x : v) n += x != 0.f;
  return n;
}

// The q-quantile (0..1) by nearest rank; NaN for an empty sample.
inline float quantile(std::vector<float> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::round(q * (v.size() - 1)))];
}

}  // namespace stenomap::test
