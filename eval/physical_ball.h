#pragma once
// The voxel offsets within a physical distance: every (dx, dy, dz) with
//   (dx sx)^2 + (dy sy)^2 + (dz sz)^2 <= r^2      (s = spacing in mm, voxel centres),
// sorted by distance (then dz, dy, dx), so the first offset is (0, 0, 0). The direction
// matrix is a rotation and does not change distances.
#include <array>
#include <cstdint>
#include <vector>

namespace stenomap::eval {

struct BallOffset {
  int64_t dx, dy, dz;
  double distance_mm;
};

std::vector<BallOffset> physical_ball(double radius_mm, const std::array<double, 3>& spacing);

}  // namespace stenomap::eval
