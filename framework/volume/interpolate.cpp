#include "framework/volume/interpolate.h"

#include <algorithm>

namespace stenomap {

float sample_linear(const Volume<float>& v, const std::array<double, 3>& point_mm) {
  const auto c = v.geometry().to_index(point_mm);
  int64_t i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double n = static_cast<double>(v.geometry().size[a]);
    const double x = std::clamp(c[a], 0.0, n - 1);
    i0[a] = std::min<int64_t>(static_cast<int64_t>(x), v.geometry().size[a] - 2 < 0 ? 0 : v.geometry().size[a] - 2);
    f[a] = x - i0[a];
  }
  auto at = [&](int dx, int dy, int dz) {
    const int64_t x = std::min(i0[0] + dx, v.nx() - 1), y = std::min(i0[1] + dy, v.ny() - 1),
                  z = std::min(i0[2] + dz, v.nz() - 1);
    return double(v(x, y, z));
  };
  const double c00 = at(0, 0, 0) + f[0] * (at(1, 0, 0) - at(0, 0, 0));
  const double c10 = at(0, 1, 0) + f[0] * (at(1, 1, 0) - at(0, 1, 0));
  const double c01 = at(0, 0, 1) + f[0] * (at(1, 0, 1) - at(0, 0, 1));
  const double c11 = at(0, 1, 1) + f[0] * (at(1, 1, 1) - at(0, 1, 1));
  const double c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
  return static_cast<float>(c0 + f[2] * (c1 - c0));
}

}  // namespace stenomap
