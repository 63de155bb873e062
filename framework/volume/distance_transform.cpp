#include "framework/volume/distance_transform.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace stenomap {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// 1-D squared distance transform of f (n samples, spacing h) into d: d[q] = min_p
// (h(q - p))^2 + f[p]. v, z: scratch of n and n + 1.
void squared_distance_1d(const float* f, float* d, int64_t n, double h, std::vector<int64_t>& v,
                         std::vector<double>& z) {
  // A line of sites only (most of the background, in distance_to_background_mm) is its
  // own transform.
  int64_t first_nonzero = 0;
  while (first_nonzero < n && f[first_nonzero] == 0.f) ++first_nonzero;
  if (first_nonzero == n) {
    std::fill(d, d + n, 0.f);
    return;
  }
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

// The same transform of a line of sites (0) and non-sites (inf), in place: the squared
// distance to the nearest site by a sweep each way (no envelope, no division). The
// forward sweep leaves in f the distance in samples to the last site before (inf: none),
// exact in float for any line shorter than 2^24.
void binary_distance_1d(float* f, int64_t n, double h) {
  float since = kInf;
  for (int64_t q = 0; q < n; ++q) {
    since = f[q] == 0.f ? 0.f : since + 1.f;
    f[q] = since;
  }
  float until = kInf;
  for (int64_t q = n - 1; q >= 0; --q) {
    until = f[q] == 0.f ? 0.f : until + 1.f;
    const float gap = std::min(f[q], until);
    if (gap == kInf) continue;
    const double dq = h * gap;
    f[q] = static_cast<float>(dq * dq);
  }
}

// In place along one axis of a volume of squared distances. Along y and z, lines that
// are neighbours in x are transformed kBlock at a time, so that every read and write of
// the volume touches kBlock contiguous floats (strided single lines thrash the cache).
constexpr int64_t kBlock = 16;

void pass(Volume<float>& sq, int axis) {
  const auto& g = sq.geometry();
  const int64_t nx = g.size[0], ny = g.size[1], nz = g.size[2];
  const int64_t n = g.size[axis];
  const double h = g.spacing[axis];
  if (axis == 0) {  // the first pass, on sites (0) and the rest (inf)
    tbb::parallel_for(int64_t{0}, ny * nz, [&](int64_t row) { binary_distance_1d(sq.data() + row * nx, n, h); });
    return;
  }
  const int64_t stride = axis == 1 ? nx : nx * ny;
  const int64_t outer = axis == 1 ? nz : ny;              // the other axis besides x
  const int64_t outer_stride = axis == 1 ? nx * ny : nx;
  const int64_t blocks = (nx + kBlock - 1) / kBlock;
  tbb::parallel_for(int64_t{0}, outer * blocks, [&](int64_t job) {
    const int64_t o = job / blocks, x0 = (job % blocks) * kBlock, w = std::min(kBlock, nx - x0);
    std::vector<float> f(n * kBlock), d(n), line(n);
    std::vector<int64_t> v(n);
    std::vector<double> z(n + 1);
    float* base = sq.data() + o * outer_stride + x0;
    for (int64_t i = 0; i < n; ++i) std::copy(base + i * stride, base + i * stride + w, f.begin() + i * kBlock);
    for (int64_t b = 0; b < w; ++b) {
      for (int64_t i = 0; i < n; ++i) line[i] = f[i * kBlock + b];
      squared_distance_1d(line.data(), d.data(), n, h, v, z);
      for (int64_t i = 0; i < n; ++i) f[i * kBlock + b] = d[i];
    }
    for (int64_t i = 0; i < n; ++i) std::copy(f.begin() + i * kBlock, f.begin() + i * kBlock + w, base + i * stride);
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
