#include "framework/volume/morphology.h"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace stenomap {

namespace {

// dst = OR of rows [lo, hi] of `src` (each `count` bytes, `stride` apart).
// (__restrict: byte pointers may alias anything, and without it the loops stay scalar.)
void or_rows(const uint8_t* src, size_t stride, int64_t lo, int64_t hi, size_t count, uint8_t* __restrict dst) {
  std::memcpy(dst, src + static_cast<size_t>(lo) * stride, count);
  for (int64_t k = lo + 1; k <= hi; ++k) {
    const uint8_t* __restrict s = src + static_cast<size_t>(k) * stride;
    for (size_t j = 0; j < count; ++j) dst[j] |= s[j];
  }
}

// One row dilated along x: `line` as 0/1 between `r` zeros in `pad` (row + 2r bytes),
// then the OR of its 2r+1 shifts written back.
void dilate_row(uint8_t* __restrict line, uint8_t* __restrict pad, size_t row, size_t r) {
  for (size_t x = 0; x < row; ++x) pad[r + x] = line[x] != 0;
  std::memcpy(line, pad, row);
  for (size_t k = 1; k <= 2 * r; ++k)
    for (size_t x = 0; x < row; ++x) line[x] |= pad[k + x];
}

}  // namespace

// Separable: x within rows, then y within slices, then z across slices, each the OR of
// 2r+1 shifted copies on contiguous memory (vectorises; no strided walks).
void dilate_cube(Volume<uint8_t>& mask, int radius) {
  if (radius <= 0 || mask.empty()) return;
  const int64_t nx = mask.nx(), ny = mask.ny(), nz = mask.nz();
  const size_t row = static_cast<size_t>(nx), slice = static_cast<size_t>(nx * ny);
  const size_t r = static_cast<size_t>(radius);
  uint8_t* m = mask.data();
  tbb::parallel_for(int64_t(0), nz, [&](int64_t z) {
    std::vector<uint8_t> tmp(slice), pad(row + 2 * r, 0);
    uint8_t* s = m + slice * static_cast<size_t>(z);
    // x: the row as 0/1 between `radius` zeros, then the OR of its 2r+1 shifts
    for (int64_t y = 0; y < ny; ++y) dilate_row(s + row * static_cast<size_t>(y), pad.data(), row, r);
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
