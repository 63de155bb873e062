#pragma once
// Small hand-built volumes for the scoring tests.
#include <array>
#include <cstdint>

#include "framework/volume/volume.h"

namespace stenomap::test {

inline Geometry grid(int64_t nx, int64_t ny, int64_t nz, std::array<double, 3> spacing = {1, 1, 1}) {
  Geometry g;
  g.size = {nx, ny, nz};
  g.spacing = spacing;
  return g;
}

// Sets the box [lo, hi] (inclusive voxel indices) to `value`.
template <class T>
void fill_box(Volume<T>& v, std::array<int64_t, 3> lo, std::array<int64_t, 3> hi, T value) {
  for (int64_t z = lo[2]; z <= hi[2]; ++z)
    for (int64_t y = lo[1]; y <= hi[1]; ++y)
      for (int64_t x = lo[0]; x <= hi[0]; ++x) v(x, y, z) = value;
}

}  // namespace stenomap::test
