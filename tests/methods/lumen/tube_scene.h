#pragma once
// Straight synthetic tubes for the cross-section tests: the voxels' partial volume by
// sub-sampling, then the scanner's Gaussian PSF.
#include <functional>

#include "framework/volume/gaussian_blur.h"
#include "framework/volume/volume.h"
#include "methods/lumen/centreline_tree.h"

namespace stenomap::test {

// A volume of `hu(y, z)` (mm from the tube axis, which runs along x), each voxel the mean
// of 4^2 sub-samples in y and z, blurred by the 0.4 mm PSF.
inline Volume<float> straight_scene(double spacing, const std::function<double(double, double, double)>& hu, double blur = 0.4) {
  Geometry g;
  g.size = {64, 41, 41};
  g.spacing = {spacing, spacing, spacing};
  g.origin = {0, -20 * spacing, -20 * spacing};
  Volume<float> v(g);
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        double acc = 0;
        for (int b = 0; b < 4; ++b)
          for (int a = 0; a < 4; ++a)
            acc += hu(x * spacing, g.origin[1] + (y + (a + 0.5) / 4 - 0.5) * spacing, g.origin[2] + (z + (b + 0.5) / 4 - 0.5) * spacing);
        v(x, y, z) = static_cast<float>(acc / 16);
      }
  gaussian_blur(v, blur);
  return v;
}

inline Branch axis_branch(const Volume<float>& v, double radius) {
  Branch b;
  const double len = (v.nx() - 1) * v.geometry().spacing[0];
  for (double s = 0; s <= len + 1e-9; s += 0.25) b.points.push_back({{s, 0, 0}, {1, 0, 0}, radius, s});
  return b;
}

}  // namespace stenomap::test
