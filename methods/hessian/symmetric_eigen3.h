#pragma once
// Eigenvalues of a real symmetric 3x3 matrix, sorted l1 >= l2 >= l3, by the analytic
// trigonometric method (Smith 1961) on the matrix shifted by its mean eigenvalue and
// scaled by its deviatoric norm, computed in double. The shift/scale makes it robust
// for repeated and near-repeated roots: the deviator's norm is ~0 there and the roots
// collapse onto the trace mean, with no cancellation in the discriminant.
#include <algorithm>  // std::clamp, std::max
#include <array>
#include <cmath>

namespace stenomap {

// Matrix [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]].
inline std::array<double, 3> symmetric_eigenvalues(double xx, double yy, double zz, double xy, double xz, double yz) {
  const double q = (xx + yy + zz) / 3.0;
  const double a = xx - q, b = yy - q, c = zz - q;
  const double off = xy * xy + xz * xz + yz * yz;
  // Branch-free (so loops over voxels vectorise): a zero deviator gives p ~ 1e-150 and
  // roots q +- 1e-150, i.e. q.
  const double p2 = std::max((a * a + b * b + c * c + 2.0 * off) / 6.0, 1e-300);
  const double p = std::sqrt(p2);
  const double inv = 1.0 / p;
  // det(B)/2 with B = (A - qI)/p
  const double ba = a * inv, bb = b * inv, bc = c * inv, bxy = xy * inv, bxz = xz * inv, byz = yz * inv;
  double r = 0.5 * (ba * (bb * bc - byz * byz) - bxy * (bxy * bc - byz * bxz) + bxz * (bxy * byz - bb * bxz));
  r = std::clamp(r, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double l1 = q + 2.0 * p * std::cos(phi);
  const double l3 = q + 2.0 * p * std::cos(phi + 2.0943951023931954923);  // + 2 pi / 3
  const double l2 = 3.0 * q - l1 - l3;
  return {l1, std::clamp(l2, l3, l1), l3};
}

}  // namespace stenomap
