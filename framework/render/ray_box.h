#pragma once
// Slab test of a ray against an axis-aligned box (the same arithmetic in the GLSL core).
#include <algorithm>
#include <cmath>
#include <utility>

#include "framework/render/camera.h"

namespace stenomap::render {

// The ray o + t d enters the box at t0 and leaves at t1 (t0 >= 0); false when it misses.
inline bool intersect_box(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi, float& t0, float& t1) {
  t0 = 0;
  t1 = 1e30f;
  for (int a = 0; a < 3; ++a) {
    float inv = 1.0f / (std::abs(d[a]) < 1e-8f ? 1e-8f : d[a]);  // no inf * 0 for axis-parallel rays
    float ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0;
}

}  // namespace stenomap::render
