#pragma once
// A disc of radius R (value 1 inside, 0 outside) blurred by a 2D Gaussian of sigma s:
// its radial profile, where it crosses half its height, and its share beyond that radius
// (the local half edge of cross_section.h, "Pass 3").
//
// In units of s (rho = R / s, x = r / s), the profile from the disc's centre is
//   p(x; rho) = int_0^rho t exp(-(x^2 + t^2) / 2) I0(x t) dt
// (a Rice distribution's CDF complement; p(0) = 1 - exp(-rho^2 / 2)). Per radian the disc
// holds rho^2 / 2; with e the first radius where p falls to 1/2, the share beyond it is
//   T(e) = rho^2 / 2 - int_0^e p(x) x dx.
// For rho >> 1 the edge is straight and T -> e / sqrt(2 pi) + 1/4; a small disc's tail is
// heavier (its half level lies inside R and its blur spreads over a larger circle). A disc
// with rho below sqrt(2 ln 2) = 1.18 never reaches 1/2.
#include <optional>

namespace stenomap {

// p(x; rho), both in units of sigma.
double blurred_disc_profile(double x, double rho);

// The disc's share beyond its half-level radius, per radian, in mm^2, for a ray from the
// centre of a disc blurred by sigma_mm whose profile crosses 1/2 at half_radius_mm:
// T(e / s) s^2 from a table over rho in [1.18, 6] (rho solved from e), the straight-edge
// limit beyond it. Nullopt for sigma_mm <= 0.
std::optional<double> blurred_disc_tail_mm2(double half_radius_mm, double sigma_mm);

}  // namespace stenomap
