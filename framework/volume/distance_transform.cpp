#include "framework/volume/distance_transform.h"

#include <tbb/parallel_for.h>

#include <limits>
#include <vector>

namespace stenomap {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// 1-D squared distance transform of f (n samples, spacing h) into d: d[q] = min_p
// (h(q - p))^2 + f[p]. v, z: scratch of n and n + 1.
void squared_distance_1d(const float* f, float* d, int64_t n, double h, std::vector<int64_t>& v,
                         std::vector<double>& z) {
  int64_t k = -1;
  const double h2 = h * h;
  for (int64_t q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    double s = 0;
    while (k >= 0) {
      const int64_t p = v[k];
      s = ((f[q] + h2 * q * q) - (f[p] + h2 * p * p)) / (2 * h2 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    std::fill(d, d + n, kInf);
    return;
  }
  int64_t j = 0;
  for (int64_t q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = h * (q - v[j]);
    d[q] = static_cast<float>(dq * dq + f[v[j]]);
  }
}

// In place along one axis of a volume of squared distances.
void pass(Volume<float>& sq, int axis) {
  const auto& g = sq.geometry();
  const int64_t n = g.size[axis];
  const int64_t stride = axis == 0 ? 1 : axis == 1 ? g.size[0] : g.size[0] * g.size[1];
  const int64_t a = axis == 0 ? g.size[1] : g.size[0];
  const int64_t b = axis == 2 ? g.size[1] : g.size[2];
  tbb::parallel_for(int64_t{0}, b, [&](int64_t ib) {
    std::vector<float> f(n), d(n);
    std::vector<int64_t> v(n);
    std::vector<double> z(n + 1);
    for (int64_t ia = 0; ia < a; ++ia) {
      int64_t base;
      if (axis == 0) base = g.size[0] * (ia + g.size[1] * ib);
      else if (axis == 1) base = ia + g.size[0] * g.size[1] * ib;
      else base = ia + g.size[0] * ib;
      float* p = sq.data() + base;
      for (int64_t i = 0; i < n; ++i) f[i] = p[i * stride];
      squared_distance_1d(f.data(), d.data(), n, g.spacing[axis], v, z);
      for (int64_t i = 0; i < n; ++i) p[i * stride] = d[i];
    }
  });
}

Volume<float> squared_distance_to(const Volume<uint8_t>& sites) {
  Volume<float> sq(sites.geometry());
  for (size_t i = 0; i < sites.voxels(); ++i) sq[i] = sites[i] ? 0.f : kInf;
  for (int axis = 0; axis < 3; ++axis) pass(sq, axis);
  return sq;
}

}  // namespace

Volume<float> distance_to_mask_mm(const Volume<uint8_t>& mask) {
  Volume<float> d = squared_distance_to(mask);
  for (float& v : d) v = std::sqrt(v);
  return d;
}

Volume<float> distance_to_background_mm(const Volume<uint8_t>& mask) {
  Volume<uint8_t> background(mask.geometry());
  for (size_t i = 0; i < mask.voxels(); ++i) background[i] = mask[i] ? 0 : 1;
  Volume<float> d = squared_distance_to(background);
  for (size_t i = 0; i < d.voxels(); ++i) d[i] = mask[i] ? std::sqrt(d[i]) : 0.f;
  return d;
}

}  // namespace stenomap
