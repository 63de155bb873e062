// The Gaussian-blurred disc (methods/lumen/blurred_disc.h): its profile against the
// closed form at the centre and its mass, and its tail against the straight-edge limit.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <tuple>

#include "methods/lumen/blurred_disc.h"

using namespace stenomap;

TEST_CASE("a blurred disc's profile: 1 - exp(-rho^2 / 2) at its centre, and it keeps the disc's mass", "[lumen][disc]") {
  for (double rho : {0.5, 1.25, 2.0, 3.5, 5.0}) {
    CAPTURE(rho);
    CHECK(blurred_disc_profile(0, rho) == Approx(1 - std::exp(-0.5 * rho * rho)).margin(1e-3));
    // int_0^inf p(x) x dx = rho^2 / 2 (the blur moves the disc's mass, it does not change it).
    double mass = 0;
    const double dx = 0.01;
    for (double x = 0.5 * dx; x < rho + 8; x += dx) mass += blurred_disc_profile(x, rho) * x * dx;
    CHECK(mass == Approx(0.5 * rho * rho).epsilon(2e-3));
    // Monotone, from the centre out.
    CHECK(blurred_disc_profile(rho, rho) < blurred_disc_profile(0.5 * rho, rho));
    CHECK(blurred_disc_profile(rho + 3, rho) < 0.01);
  }
  // Against scipy: p(x; rho) is the Rice CDF at rho with nu = x and sigma 1 (a Gaussian
  // sample about a point x from the centre falls in the disc), written with
  //   python3 -c "from scipy.stats import rice; print(rice.cdf(rho, x))"  (SciPy 1.10).
  for (auto [x, rho, peer] : {std::tuple{0.5, 1.5, 0.630931}, {1.5, 1.5, 0.356284}, {2.5, 1.5, 0.102051},
                              {1.0, 3.0, 0.956284}, {3.0, 3.0, 0.432520}, {4.0, 3.0, 0.125896}, {2.0, 0.8, 0.049518}}) {
    CAPTURE(x, rho);
    CHECK(blurred_disc_profile(x, rho) == Approx(peer).margin(5e-4));
  }
  // A wide disc's half level lies at its edge (to s^2 / 2R).
  CHECK(blurred_disc_profile(6.0 - 1.0 / 12, 6.0) == Approx(0.5).margin(0.01));
}

TEST_CASE("a blurred disc's tail beyond its half level: a straight edge's when wide, heavier when small", "[lumen][disc]") {
  const double s = 0.4, straight = 1 / std::sqrt(2 * std::numbers::pi);
  CHECK_FALSE(blurred_disc_tail_mm2(1.0, 0).has_value());
  // Wide: e s / sqrt(2 pi) + s^2 / 4 (within 1 % from e = 5 s on, exactly beyond the table).
  for (double e : {2.0, 3.0, 5.0}) {
    CAPTURE(e);
    CHECK(*blurred_disc_tail_mm2(e, s) == Approx(e * s * straight + 0.25 * s * s).epsilon(0.01));
  }
  // Small: heavier than the straight edge's (0.120 against 0.088 mm^2 at e = 0.3 mm), and
  // the tail grows with e.
  double last = 0;
  for (double e : {0.1, 0.3, 0.5, 0.8, 1.2, 2.0}) {
    CAPTURE(e);
    const double t = *blurred_disc_tail_mm2(e, s);
    CHECK(t >= e * s * straight + 0.25 * s * s - 1e-9);
    CHECK(t > last);
    last = t;
  }
  CHECK(*blurred_disc_tail_mm2(0.3, s) > 1.3 * (0.3 * s * straight + 0.25 * s * s));
  // Consistent with the profile: a disc of rho = 2 has its half level at e, and the
  // integral of p x dx inside e plus the tail is its mass, rho^2 / 2 (in units of s).
  const double rho = 2.0;
  double x = 0, inner = 0;
  const double dx = 0.001;
  while (blurred_disc_profile(x + 0.5 * dx, rho) >= 0.5) inner += blurred_disc_profile(x + 0.5 * dx, rho) * (x + 0.5 * dx) * dx, x += dx;
  CHECK(inner + *blurred_disc_tail_mm2(x * s, s) / (s * s) == Approx(0.5 * rho * rho).epsilon(5e-3));
}
