#pragma once
// Sampling a volume at a texture coordinate exactly as an OpenGL 3-D texture with
// CLAMP_TO_EDGE does: continuous index c = pos * n - 1/2 clamped to [0, n-1], then
// trilinear interpolation (GL_LINEAR) or the voxel floor(pos * n) (GL_NEAREST).
#include <algorithm>
#include <cmath>

#include "framework/render/camera.h"
#include "framework/volume/volume.h"

namespace stenomap::render {

template <class T>
class TextureSampler {
 public:
  TextureSampler(const Volume<T>& v, float scale) : v_(&v), scale_(scale) {}

  float linear(const Vec3& pos) const {
    int i0[3], i1[3];
    float f[3];
    for (int a = 0; a < 3; ++a) {
      const int n = static_cast<int>(v_->geometry().size[a]);
      float c = std::clamp(pos[a] * n - 0.5f, 0.0f, float(n - 1));
      i0[a] = std::min(static_cast<int>(c), n - 1);
      i1[a] = std::min(i0[a] + 1, n - 1);
      f[a] = c - i0[a];
    }
    auto at = [&](int x, int y, int z) { return float((*v_)(x, y, z)); };
    float c00 = at(i0[0], i0[1], i0[2]) + f[0] * (at(i1[0], i0[1], i0[2]) - at(i0[0], i0[1], i0[2]));
    float c10 = at(i0[0], i1[1], i0[2]) + f[0] * (at(i1[0], i1[1], i0[2]) - at(i0[0], i1[1], i0[2]));
    float c01 = at(i0[0], i0[1], i1[2]) + f[0] * (at(i1[0], i0[1], i1[2]) - at(i0[0], i0[1], i1[2]));
    float c11 = at(i0[0], i1[1], i1[2]) + f[0] * (at(i1[0], i1[1], i1[2]) - at(i0[0], i1[1], i1[2]));
    float c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
    return (c0 + f[2] * (c1 - c0)) * scale_;
  }

  float nearest(const Vec3& pos) const {
    int i[3];
    for (int a = 0; a < 3; ++a) {
      const int n = static_cast<int>(v_->geometry().size[a]);
      i[a] = std::clamp(static_cast<int>(std::floor(pos[a] * n)), 0, n - 1);
    }
    return float((*v_)(i[0], i[1], i[2])) * scale_;
  }

 private:
  const Volume<T>* v_;
  float scale_;
};

}  // namespace stenomap::render
