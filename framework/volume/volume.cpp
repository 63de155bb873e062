#include "framework/volume/volume.h"

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <limits>

#include "framework/util/error.h"

namespace stenomap {

std::shared_ptr<void> allocate_voxels(size_t bytes) {
  constexpr size_t kHuge = size_t(2) << 20;
  if (bytes < kHuge) return std::shared_ptr<void>(::operator new(std::max<size_t>(bytes, 1)), [](void* p) { ::operator delete(p); });
  const size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  void* p = std::aligned_alloc(kHuge, rounded);
  if (!p) throw std::bad_alloc();
  ::madvise(p, rounded, MADV_HUGEPAGE);  // advisory: ignored where THP is off
  return std::shared_ptr<void>(p, [](void* q) { std::free(q); });
}

bool Geometry::same_grid(const Geometry& o, double tol) const {
  if (size != o.size) return false;
  for (int i = 0; i < 3; ++i)
    if (std::abs(spacing[i] - o.spacing[i]) > tol || std::abs(origin[i] - o.origin[i]) > tol) return false;
  for (int i = 0; i < 9; ++i)
    if (std::abs(direction[i] - o.direction[i]) > tol) return false;
  return true;
}

std::array<double, 3> Geometry::to_physical(const std::array<double, 3>& idx) const {
  std::array<double, 3> p{};
  for (int r = 0; r < 3; ++r) {
    p[r] = origin[r];
    for (int c = 0; c < 3; ++c) p[r] += direction[3 * r + c] * spacing[c] * idx[c];
  }
  return p;
}

std::array<int64_t, 3> Geometry::nearest_voxel(const std::array<double, 3>& point) const {
  const auto c = to_index(point);
  std::array<int64_t, 3> v{};
  for (int a = 0; a < 3; ++a) v[a] = std::clamp<int64_t>(std::llround(c[a]), 0, std::max<int64_t>(size[a] - 1, 0));
  return v;
}

std::array<double, 3> Geometry::to_index(const std::array<double, 3>& point) const {
  // direction is orthonormal in practice, but invert it generally (3x3 adjugate).
  const auto& d = direction;
  double det = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) + d[2] * (d[3] * d[7] - d[4] * d[6]);
  std::array<double, 9> inv{(d[4] * d[8] - d[5] * d[7]) / det, (d[2] * d[7] - d[1] * d[8]) / det,
                            (d[1] * d[5] - d[2] * d[4]) / det, (d[5] * d[6] - d[3] * d[8]) / det,
                            (d[0] * d[8] - d[2] * d[6]) / det, (d[2] * d[3] - d[0] * d[5]) / det,
                            (d[3] * d[7] - d[4] * d[6]) / det, (d[1] * d[6] - d[0] * d[7]) / det,
                            (d[0] * d[4] - d[1] * d[3]) / det};
  std::array<double, 3> q{point[0] - origin[0], point[1] - origin[1], point[2] - origin[2]};
  std::array<double, 3> idx{};
  for (int r = 0; r < 3; ++r) {
    double s = 0;
    for (int c = 0; c < 3; ++c) s += inv[3 * r + c] * q[c];
    idx[r] = s / spacing[r];
  }
  return idx;
}

std::string Geometry::describe() const {
  return fmt::format("{}x{}x{} @ {:g}x{:g}x{:g} mm", size[0], size[1], size[2], spacing[0], spacing[1], spacing[2]);
}

Volume<uint8_t> quantize_unit_interval(const Volume<float>& map) {
  Volume<uint8_t> out = map.like<uint8_t>();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, map.voxels()), [&](const auto& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      float v = map[i];
      v = std::isnan(v) ? 0.f : std::clamp(v, 0.f, 1.f);
      out[i] = static_cast<uint8_t>(std::lround(v * 255.f));
    }
  });
  return out;
}

Volume<float> dequantize_unit_interval(const Volume<uint8_t>& map) {
  Volume<float> out = map.like<float>();
  for (size_t i = 0; i < map.voxels(); ++i) out[i] = static_cast<float>(map[i]) / 255.f;
  return out;
}

VolumeStatistics statistics(const Volume<float>& v) {
  struct Acc {
    double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
    double sum = 0, sum2 = 0;
    size_t n = 0, nan = 0;
  };
  Acc acc = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, v.voxels(), 1 << 16), Acc{},
      [&](const auto& r, Acc a) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
          double x = v[i];
          if (!std::isfinite(x)) {
            ++a.nan;
            continue;
          }
          a.min = std::min(a.min, x);
          a.max = std::max(a.max, x);
          a.sum += x;
          a.sum2 += x * x;
          ++a.n;
        }
        return a;
      },
      [](Acc a, const Acc& b) {
        a.min = std::min(a.min, b.min);
        a.max = std::max(a.max, b.max);
        a.sum += b.sum;
        a.sum2 += b.sum2;
        a.n += b.n;
        a.nan += b.nan;
        return a;
      });
  VolumeStatistics s;
  s.nan_count = acc.nan;
  s.finite_count = acc.n;
  if (acc.n) {
    s.min = acc.min;
    s.max = acc.max;
    s.mean = acc.sum / static_cast<double>(acc.n);
    s.std = std::sqrt(std::max(0.0, acc.sum2 / static_cast<double>(acc.n) - s.mean * s.mean));
  }
  return s;
}

void require_finite(const Volume<float>& v, const std::string& what) {
  size_t bad = 0;
  for (size_t i = 0; i < v.voxels(); ++i) bad += !std::isfinite(v[i]);
  if (bad) throw runtime_error(what, fmt::format("{} voxels are NaN or infinite; expected finite intensities", bad));
}

}  // namespace stenomap
