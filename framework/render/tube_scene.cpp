#include "framework/render/tube_scene.h"

#include <algorithm>
#include <cmath>

namespace stenomap::render {

TubeScene three_tube_scene(int n, double spacing_mm) {
  Geometry g;
  g.size = {n, n, n};
  g.spacing = {spacing_mm, spacing_mm, spacing_mm};
  TubeScene s{Volume<float>(g, -100.0f), Volume<float>(g, 0.0f)};
  const double extent = n * spacing_mm, radius = extent / 12, sigma = extent / 20;
  const double degrees[3] = {0.5, 0.7, 0.9};
  for (int64_t z = 0; z < n; ++z)
    for (int64_t y = 0; y < n; ++y)
      for (int64_t x = 0; x < n; ++x) {
        const double px = (x + 0.5) * spacing_mm, py = (y + 0.5) * spacing_mm, pz = (z + 0.5) * spacing_mm;
        const double dz = pz - extent / 2, bump = std::exp(-dz * dz / (2 * sigma * sigma));
        for (int t = 0; t < 3; ++t) {
          const double cx = extent * (t + 1) / 4, d = std::hypot(px - cx, py - extent / 2);
          const double r = radius * (1 - degrees[t] * bump);
          // Partial volume over one voxel at the wall.
          const double inside = std::clamp((r - d) / spacing_mm + 0.5, 0.0, 1.0);
          s.intensity(x, y, z) = std::max(s.intensity(x, y, z), float(-100 + 500 * inside));
          if (d < r) s.map(x, y, z) = std::max(s.map(x, y, z), float(degrees[t] * bump * (1 - d * d / (r * r))));
        }
      }
  return s;
}

}  // namespace stenomap::render
