// A cross-section's plane image deblurred in 2D (methods/lumen/section_deconvolution.h),
// and the calcium sections measured on it (cross_section.h, pass 3).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "framework/registry/registry.h"
#include "methods/lumen/cross_section.h"
#include "methods/lumen/lumen_profile.h"
#include "methods/lumen/section_deconvolution.h"
#include "tests/methods/lumen/tube_scene.h"

using namespace stenomap;
using stenomap::test::axis_branch;
using stenomap::test::straight_scene;

namespace {

// A 2r disc of `inside` HU in -100 HU on a grid of `m` samples each side, step h.
SectionImage disc_image(double r, double inside, int m, double h) {
  SectionImage s;
  s.m = m, s.side = 2 * m + 1, s.h = h;
  s.u = {1, 0, 0}, s.w = {0, 1, 0};
  s.values.resize(static_cast<size_t>(s.side) * s.side);
  for (int j = 0; j < s.side; ++j)
    for (int i = 0; i < s.side; ++i) s.at(i, j) = std::hypot((i - m) * h, (j - m) * h) < r ? inside : -100.0;
  return s;
}

double l1_distance(const SectionImage& a, const SectionImage& b) {
  double d = 0;
  for (size_t q = 0; q < a.values.size(); ++q) d += std::abs(a.values[q] - b.values[q]);
  return d;
}

double flux(const SectionImage& a, double floor_hu) {
  double f = 0;
  for (double v : a.values) f += v - floor_hu;
  return f;
}

double diameter(const CrossSection& cs) { return 2 * std::sqrt(cs.area_mm2 / std::numbers::pi); }

}  // namespace

TEST_CASE("Richardson-Lucy in the plane: closer to the disc than its blur, flux kept, a flat image unchanged", "[lumen][deconvolution]") {
  const SectionImage truth = disc_image(0.65, 400, 40, 0.1);
  const SectionImage blurred = blur_section(truth, 0.4);
  const double floor_hu = -400;
  double previous = l1_distance(blurred, truth);
  for (int iterations : {5, 10, 40}) {
    CAPTURE(iterations);
    const SectionImage sharp = deconvolve_section(blurred, 0.4, iterations, floor_hu);
    const double err = l1_distance(sharp, truth);
    CHECK(err < previous);  // each more step goes on towards the disc
    previous = err;
    CHECK(flux(sharp, floor_hu) == Approx(flux(blurred, floor_hu)).epsilon(2e-3));
  }
  // The centre of a disc of radius R blurred by 0.4 mm reads 400 - 500 exp(-R^2 / 0.32),
  // R = h sqrt(N / pi) for the N samples of the sampled disc; ten steps give back most of
  // the lost contrast.
  double inside = 0;
  for (double v : truth.values) inside += v > 0;
  const double R2 = 0.01 * inside / std::numbers::pi;
  CHECK(blurred.at(40, 40) == Approx(400 - 500 * std::exp(-R2 / 0.32)).margin(2.5));  // the kernel ends at 3 sigma
  CHECK(deconvolve_section(blurred, 0.4, 10, floor_hu).at(40, 40) > 350);
  // No structure, nothing to undo; no sigma or no steps, the image as it was.
  SectionImage flat = disc_image(0, 0, 10, 0.1);
  for (double& v : flat.values) v = 250;
  for (double v : deconvolve_section(flat, 0.4, 10, floor_hu).values) CHECK(v == Approx(250).margin(1e-6));
  CHECK(deconvolve_section(blurred, 0, 10, floor_hu).values == blurred.values);
  CHECK(deconvolve_section(blurred, 0.4, 0, floor_hu).values == blurred.values);
}

TEST_CASE("a lumen beside calcium, the centreline through their blob: measured from the lumen's own centre", "[lumen][section]") {
  auto p = LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {})).cross_section;
  // A 3 mm vessel with a 6 mm eccentric stenosis: the lumen (radius 0.65 mm) pushed 0.6 mm
  // to one side by a calcium block (750 HU) on the other, non-calcified plaque (45 HU)
  // between; the branch runs along the vessel's axis, through the calcium's edge.
  const double r = 0.65;
  auto ct = straight_scene(0.35, [&](double x, double y, double z) {
    const double d = std::hypot(y, z);
    if (std::abs(x - 11) > 3) return d < 1.5 ? 400.0 : -100.0;
    if (std::hypot(y - 0.6, z) < r) return 400.0;
    if (d < 1.5) return y < -0.1 ? 750.0 : 45.0;
    return -100.0;
  });
  const Branch b = axis_branch(ct, 1.5);
  const size_t mid = b.points.size() / 2;
  p.calcium_recentre = false;
  const auto centred = measure_cross_sections(ct, b, p);
  p.calcium_recentre = true;
  auto sections = measure_cross_sections(ct, b, p);
  REQUIRE(sections[mid].holds_calcium);
  const double at_centreline = diameter(centred[mid]), recentred = diameter(sections[mid]);
  remeasure_sections(ct, b, p, 0.4, {}, sections);
  const double deblurred = diameter(sections[mid]);
  CAPTURE(at_centreline, recentred, deblurred);
  // From the centreline point the rays start in the calcium's blur and the lumen is lost;
  // from the lumen's centre it is measured, on the CT and on the deblurred plane (1.33 and
  // 1.23 mm for 1.3 when written).
  CHECK(at_centreline < 0.6 * 2 * r);
  CHECK(recentred == Approx(2 * r).epsilon(0.1));
  CHECK(deblurred == Approx(2 * r).epsilon(0.1));
  CHECK(sections[mid].holds_calcium);
}

TEST_CASE("a lumen inside a calcium ring (a known limit): the deblurred section reads it closer, still narrow", "[lumen][section]") {
  auto p = LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {})).cross_section;
  // A 6 mm stenosis in a 3-3.4 mm vessel: the lumen (radius r) in a ring of calcium 0.8 mm
  // thick over 270 degrees and non-calcified plaque (45 HU) over the rest, at the 0.4 mm
  // PSF: one bright blob. The blooming rule (tissue darker than blood near calcium is not
  // lumen) takes the lumen's own blurred edge too (docs/lumen-profile.md, "Known limits").
  for (double r : {0.7, 0.9}) {
    CAPTURE(r);
    auto ct = straight_scene(0.35, [&](double x, double y, double z) {
      const double d = std::hypot(y, z);
      if (std::abs(x - 11) > 3) return d < r + 0.8 ? 400.0 : -100.0;
      if (d < r) return 400.0;
      if (d < r + 0.8) return y < -0.7071 * d ? 45.0 : 750.0;
      return -100.0;
    });
    const Branch b = axis_branch(ct, r + 0.8);
    auto sections = measure_cross_sections(ct, b, p);
    const size_t mid = sections.size() / 2;
    REQUIRE(sections[mid].holds_calcium);
    const double blurred = diameter(sections[mid]);
    remeasure_sections(ct, b, p, 0.4, {}, sections);
    const double sharp = diameter(sections[mid]);
    CAPTURE(blurred, sharp);
    CHECK(sharp > blurred);
    CHECK(sharp < 2 * r);
    CHECK(sharp == Approx(2 * r).epsilon(0.3));
    // Without steps the pass changes no calcium section.
    auto again = measure_cross_sections(ct, b, p);
    p.calcium_deblur_iterations = 0;
    remeasure_sections(ct, b, p, 0.4, {}, again);
    CHECK(diameter(again[mid]) == Approx(blurred));
    p.calcium_deblur_iterations = 10;
  }
}
