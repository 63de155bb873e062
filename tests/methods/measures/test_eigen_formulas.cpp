// Every formula of eigen_measures.h on hand-picked eigenvalues against values computed by
// hand from the published formulas (Python's math module, the arithmetic in each row's
// comment), and the sign conditions that make each one zero.
#include <catch2/catch.hpp>

#include <cmath>

#include "methods/measures/eigen_measures.h"

using namespace stenomap;

TEST_CASE("eq. 3.4-3.6: R_blob, R_sheet and R_noise on (-0.1, -1, -2)", "[measures][formulas]") {
  CHECK(r_blob(-0.1f, -1.f, -2.f) == Approx(0.0707107));  // 0.1 / sqrt(2)
  CHECK(r_sheet(-1.f, -2.f) == Approx(0.5));
  CHECK(r_noise(-0.1f, -1.f, -2.f) == Approx(2.2383029));  // sqrt(5.01)
  CHECK(std::isinf(r_blob(-1.f, 0.f, -2.f)));
  CHECK(r_sheet(-1.f, 0.f) == 0.f);
}

TEST_CASE("eq. 3.3: the line test, published and cross-section conditions", "[measures][formulas]") {
  LineThresholds t;  // the published thresholds of eq. 3.3
  t.t_blob = 0.35f, t.t_sheet = 0.25f, t.t_noise = 0.0035f, t.t_g = 0.001f;
  t.gradient_test = false;
  CHECK(is_line(-0.1f, -1.f, -2.f, 0.f, t));      // R_blob 0.07 < 0.35, R_sheet 0.5 > 0.25
  CHECK_FALSE(is_line(0.1f, -1.f, -2.f, 0.f, t));  // published: l1 must be negative
  t.condition = LineCondition::CrossSection;
  CHECK(is_line(0.1f, -1.f, -2.f, 0.f, t));        // a dip along the tube is allowed
  CHECK_FALSE(is_line(-0.1f, -0.2f, -2.f, 0.f, t));  // R_sheet 0.1: a sheet
  t.gradient_test = true;
  CHECK_FALSE(is_line(-0.1f, -1.f, -2.f, 0.01f, t));  // G_l1 above T_G
}

TEST_CASE("eq. 3.7-3.9: the constriction measure on (0.9, -1, -1.05) for each l1 normalisation", "[measures][formulas]") {
  ConstrictionParams p;
  p.alpha = 0.115f, p.beta = 0.185f;  // the published values
  // F_L = exp(-(1 - 1/1.05)^2 / (2 alpha^2)); F_N = exp(-(1 - n)^2 / (2 beta^2)).
  p.normalization = Lambda1Normalization::Lambda3;  // n = 0.9 / 1.05
  CHECK(constriction(0.9f, -1.f, -1.05f, p) == Approx(0.6812148).epsilon(1e-4));
  p.normalization = Lambda1Normalization::Norm;  // n = 0.9 / sqrt(0.81 + 1 + 1.1025)
  CHECK(constriction(0.9f, -1.f, -1.05f, p) == Approx(0.0351117).epsilon(1e-4));
  p.normalization = Lambda1Normalization::None;  // n = 0.9
  CHECK(constriction(0.9f, -1.f, -1.05f, p) == Approx(0.7930868).epsilon(1e-4));
  CHECK(constriction(-0.9f, -1.f, -1.05f, p) == 0.f);  // l1 <= 0: no constriction
  CHECK(constriction(0.9f, 0.1f, -1.05f, p) == 0.f);   // not a tube cross-section
  p.t_noise = 3.f;                                      // R_noise 1.706 < 3
  CHECK(constriction(0.9f, -1.f, -1.05f, p) == 0.f);
}

TEST_CASE("Frangi, Sato and Jerman on hand-picked eigenvalues", "[measures][formulas]") {
  // Frangi, alpha = beta = 0.5, c = 1: Ra 0.5, Rb 0.1/sqrt(2), S^2 5.01:
  // (1 - e^-0.5) e^-0.01 (1 - e^-2.505).
  CHECK(frangi(-0.1f, -1.f, -2.f, 0.5f, 0.5f, 1.f) == Approx(0.3577372).epsilon(1e-5));
  CHECK(frangi(-2.f, -0.1f, -1.f, 0.5f, 0.5f, 1.f) == Approx(0.3577372).epsilon(1e-5));  // order by magnitude
  CHECK(frangi(-0.1f, 1.f, -2.f, 0.5f, 0.5f, 1.f) == 0.f);  // a positive large eigenvalue: dark structure
  // Sato, alpha1 0.5, alpha2 2, lc = -l2 = 1: exp(-0.01 / (2 0.25)) and, l1 > 0, exp(-0.25 / 8).
  CHECK(sato(-0.1f, -1.f, -2.f, 0.5f, 2.f) == Approx(0.9801987).epsilon(1e-5));
  CHECK(sato(0.5f, -1.f, -2.f, 0.5f, 2.f) == Approx(0.9692332).epsilon(1e-5));
  CHECK(sato(-0.1f, 0.5f, -2.f, 0.5f, 2.f) == 0.f);
  // Jerman: m2 0.5, m3 2 > tau_max 1.5 so lrho 2; m2 < lrho/2: 0.25 1.5 (3 / 2.5)^3 = 0.648.
  CHECK(jerman(-0.5f, -2.f, 1.5f) == Approx(0.648).epsilon(1e-5));
  CHECK(jerman(-1.f, -2.f, 1.5f) == 1.f);              // m2 >= lrho / 2
  CHECK(jerman(-0.5f, -1.f, 1.5f) == Approx(0.25 * 1.0 * std::pow(3 / 2.0, 3)).epsilon(1e-5));  // lrho = tau_max
  CHECK(jerman(0.5f, -2.f, 1.5f) == 0.f);
}
