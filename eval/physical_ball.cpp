#include "eval/physical_ball.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace stenomap::eval {

std::vector<BallOffset> physical_ball(double radius_mm, const std::array<double, 3>& spacing) {
  const double r2 = radius_mm * radius_mm * (1 + 1e-9);  // a voxel exactly at the radius counts
  std::array<int64_t, 3> reach{};
  for (int a = 0; a < 3; ++a) reach[a] = static_cast<int64_t>(std::floor(radius_mm / spacing[a] + 1e-9));
  std::vector<BallOffset> ball;
  for (int64_t dz = -reach[2]; dz <= reach[2]; ++dz)
    for (int64_t dy = -reach[1]; dy <= reach[1]; ++dy)
      for (int64_t dx = -reach[0]; dx <= reach[0]; ++dx) {
        const double d2 = std::pow(dx * spacing[0], 2) + std::pow(dy * spacing[1], 2) + std::pow(dz * spacing[2], 2);
        if (d2 <= r2) ball.push_back({dx, dy, dz, std::sqrt(d2)});
      }
  std::sort(ball.begin(), ball.end(), [](const BallOffset& a, const BallOffset& b) {
    return std::tie(a.distance_mm, a.dz, a.dy, a.dx) < std::tie(b.distance_mm, b.dz, b.dy, b.dx);
  });
  return ball;
}

}  // namespace stenomap::eval
