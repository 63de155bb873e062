#pragma once
// Measurements on phantom volumes that the tests compare with the generator's JSON,
// made independently of the generator: from the written masks only.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "framework/volume/volume.h"

namespace stenomap::test {

inline Eigen::Vector3d vec(const nlohmann::json& a) { return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()}; }

// Whether the mask is set at the voxel nearest to a physical point (0 outside).
inline bool mask_at(const Volume<uint8_t>& m, const Eigen::Vector3d& p) {
  const auto i = m.geometry().to_index({p.x(), p.y(), p.z()});
  const int64_t x = std::lround(i[0]), y = std::lround(i[1]), z = std::lround(i[2]);
  return m.inside(x, y, z) && m(x, y, z);
}

// Lumen diameter (mm) of the mask in the plane through `centre` perpendicular to
// `direction`: the area of the mask's cross-section within `radius` mm, sampled every
// 0.02 mm, as the diameter of the disc of that area.
inline double lumen_diameter(const Volume<uint8_t>& mask, const Eigen::Vector3d& centre, const Eigen::Vector3d& direction,
                             double radius) {
  const Eigen::Vector3d t = direction.normalized(), u = t.unitOrthogonal(), v = t.cross(u);
  const double step = 0.02;
  int64_t hits = 0;
  for (double a = -radius; a <= radius; a += step)
    for (double b = -radius; b <= radius; b += step)
      if (a * a + b * b <= radius * radius && mask_at(mask, centre + a * u + b * v)) ++hits;
  return 2 * std::sqrt(hits * step * step / std::numbers::pi);
}

}  // namespace stenomap::test
