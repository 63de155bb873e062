#include "methods/lumen/blurred_disc.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace stenomap {
namespace {

constexpr double kRhoMin = 1.18, kRhoMax = 6.0, kRhoStep = 0.05;  // table of T over rho
constexpr double kXStep = 0.02;                                    // radial integration step

// Simpson's rule over [a, b] with an even number of steps.
template <class F>
double simpson(F f, double a, double b, int steps) {
  if (b <= a) return 0;
  const double h = (b - a) / steps;
  double acc = f(a) + f(b);
  for (int i = 1; i < steps; ++i) acc += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return acc * h / 3;
}

struct TailTable {
  std::vector<double> e, tail;  // half-level radius and T(e), both in units of sigma, e increasing
  TailTable() {
    for (double rho = kRhoMin; rho <= kRhoMax + 1e-9; rho += kRhoStep) {
      // Walk out until p < 1/2, integrating p x dx on the way (trapezoids).
      double x = 0, prev = blurred_disc_profile(0, rho), inner = 0;
      if (prev < 0.5) continue;
      for (;;) {
        const double xn = x + kXStep, pn = blurred_disc_profile(xn, rho);
        if (pn < 0.5) {
          const double xe = x + kXStep * (prev - 0.5) / (prev - pn);
          const double pe = 0.5;
          inner += 0.5 * (prev * x + pe * xe) * (xe - x);
          e.push_back(xe);
          tail.push_back(0.5 * rho * rho - inner);
          break;
        }
        inner += 0.5 * (prev * x + pn * xn) * kXStep;
        x = xn, prev = pn;
      }
    }
  }
};

}  // namespace

double blurred_disc_profile(double x, double rho) {
  // The integrand is smooth, ~1 wide in t: 3 Simpson steps per unit hold it to ~1e-4.
  const int steps = std::max(12, 2 * static_cast<int>(std::ceil(1.5 * rho)));
  return simpson([x](double t) { return t * std::exp(-0.5 * (x * x + t * t)) * std::cyl_bessel_i(0.0, x * t); }, 0.0,
                 rho, steps);
}

std::optional<double> blurred_disc_tail_mm2(double half_radius_mm, double sigma_mm) {
  if (sigma_mm <= 0) return std::nullopt;
  static const TailTable table;
  const double xe = std::max(0.0, half_radius_mm / sigma_mm);
  double t;
  if (table.e.empty() || xe >= table.e.back()) {
    t = xe / std::sqrt(2 * std::numbers::pi) + 0.25;  // a straight edge
  } else if (xe <= table.e.front()) {
    t = table.tail.front();
  } else {
    const size_t k = static_cast<size_t>(std::upper_bound(table.e.begin(), table.e.end(), xe) - table.e.begin());
    const double w = (xe - table.e[k - 1]) / (table.e[k] - table.e[k - 1]);
    t = table.tail[k - 1] + w * (table.tail[k] - table.tail[k - 1]);
  }
  return t * sigma_mm * sigma_mm;
}

}  // namespace stenomap
