#include "framework/volume/morphology.h"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace stenomap {

namespace {

// dst = OR of rows [lo, hi] of `src` (each `count` bytes, `stride` apart).
void or_rows(const uint8_t* src, size_t stride, int64_t lo, int64_t hi, size_t count, uint8_t* dst) {
  std::memcpy(dst, src + static_cast<size_t>(lo) * stride, count);
  for (int64_t k = lo + 1; k <= hi; ++k) {
    const uint8_t* s = src + static_cast<size_t>(k) * stride;
    for (size_t j = 0; j < count; ++j) dst[j] |= s[j];
  }
}

}  // namespace

// Separable: x within rows, then y within slices, then z across slices, each a
// running OR over 2r+1 neighbours on contiguous memory (vectorises; no strided walks).
void dilate_cube(Volume<uint8_t>& mask, int radius) {
  if (radius <= 0 || mask.empty()) return;
  const int64_t nx = mask.nx(), ny = mask.ny(), nz = mask.nz();
  const size_t row = static_cast<size_t>(nx), slice = static_cast<size_t>(nx * ny);
  uint8_t* m = mask.data();
  for (size_t i = 0; i < mask.voxels(); ++i) m[i] = m[i] != 0;
  tbb::parallel_for(int64_t(0), nz, [&](int64_t z) {
    std::vector<uint8_t> tmp(slice);
    uint8_t* s = m + slice * static_cast<size_t>(z);
    // x
    for (int64_t y = 0; y < ny; ++y) {
      uint8_t* r = s + row * static_cast<size_t>(y);
      std::memcpy(tmp.data(), r, row);
      for (int64_t x = 0; x < nx; ++x) {
        uint8_t v = 0;
        for (int64_t k = std::max<int64_t>(0, x - radius); k <= std::min(nx - 1, x + radius); ++k) v |= tmp[k];
        r[x] = v;
      }
    }
    // y
    std::memcpy(tmp.data(), s, slice);
    for (int64_t y = 0; y < ny; ++y)
      or_rows(tmp.data(), row, std::max<int64_t>(0, y - radius), std::min(ny - 1, y + radius), row, s + row * static_cast<size_t>(y));
  });
  // z
  Volume<uint8_t> src = mask.clone();
  tbb::parallel_for(int64_t(0), nz, [&](int64_t z) {
    or_rows(src.data(), slice, std::max<int64_t>(0, z - radius), std::min(nz - 1, z + radius), slice, m + slice * static_cast<size_t>(z));
  });
}

}  // namespace stenomap
