// The PSF pass's sections cut about the lumen's centroids (methods/lumen/lumen_centring.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>

#include "framework/registry/registry.h"
#include "methods/lumen/cross_section.h"
#include "methods/lumen/lumen_centring.h"
#include "methods/lumen/lumen_profile.h"
#include "tests/methods/lumen/tube_scene.h"

using namespace stenomap;
using stenomap::test::straight_scene;

namespace {

CrossSectionParams section_defaults() {
  return LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {})).cross_section;
}

// A branch along x from x0 to x1 every 0.25 mm, `y(x)` off the axis, tangents by chord.
Branch branch_along_x(double x0, double x1, double radius, const std::function<double(double)>& y) {
  Branch b;
  for (double x = x0; x <= x1 + 1e-9; x += 0.25) {
    CentrelinePoint cp;
    cp.position_mm = {x, y(x), 0};
    cp.radius_mm = radius;
    cp.arc_mm = b.points.empty() ? 0.0 : b.points.back().arc_mm + std::hypot(0.25, cp.position_mm[1] - b.points.back().position_mm[1]);
    b.points.push_back(cp);
  }
  chord_tangents(b.points, 3.0);
  return b;
}

}  // namespace

TEST_CASE("sections cut about the lumen's centroids: a centreline that reaches the vessel from its wall tilts them no more", "[lumen][section]") {
  // A straight 3.2 mm tube along x; the centreline starts 1 mm off its axis and reaches it
  // 4 mm later, as a root does through an ostium's funnel: its chords tilt the sections
  // there. The lumen in a tilted plane is an ellipse about the axis, so the sections'
  // centroids lie on the axis.
  const double r = 1.6;
  const Volume<float> v = straight_scene(0.4, [&](double, double y, double z) { return std::hypot(y, z) < r ? 400.0 : -100.0; });
  const Branch b = branch_along_x(2, 23, r, [](double x) { return std::max(0.0, 1.0 - (x - 2) / 4); });
  const CrossSectionParams p = section_defaults();
  const std::vector<CrossSection> first = measure_cross_sections(v, b, p);
  const Branch centred = lumen_centred_branch(v, b, first, 3.0);
  REQUIRE(centred.points.size() == b.points.size());
  auto tilt_deg = [](const CentrelinePoint& cp) { return std::acos(std::min(1.0, std::abs(cp.tangent[0]))) * 180 / std::numbers::pi; };
  const std::vector<CrossSection> again = measure_cross_sections(v, centred, p);
  double worst_tilt = 0, worst_centred_tilt = 0, worst_offset = 0, widest = 0, widest_centred = 0;
  for (size_t k = 0; k < b.points.size(); ++k) {
    const double x = b.points[k].position_mm[0];
    if (x < 3 || x > 8) continue;  // where the chords tilt, away from the volume's end
    worst_tilt = std::max(worst_tilt, tilt_deg(b.points[k]));
    worst_centred_tilt = std::max(worst_centred_tilt, tilt_deg(centred.points[k]));
    worst_offset = std::max(worst_offset, std::hypot(centred.points[k].position_mm[1], centred.points[k].position_mm[2]));
    widest = std::max(widest, 2 * std::sqrt(first[k].area_mm2 / std::numbers::pi));
    widest_centred = std::max(widest_centred, 2 * std::sqrt(again[k].area_mm2 / std::numbers::pi));
  }
  const double healthy = 2 * std::sqrt(again[b.points.size() / 2].area_mm2 / std::numbers::pi);  // at x = 12.5, on the axis
  CAPTURE(worst_tilt, worst_centred_tilt, worst_offset, widest, widest_centred, healthy);
  CHECK(worst_tilt > 10);  // the premise: the centreline's own chords tilt the sections
  // The offsets' Gaussian mean rounds the approach's end (x = 6) and, one-sided, leaves
  // under 0.1 mm of it at the branch's start: the chords there tilt by under 4 degrees.
  CHECK(worst_centred_tilt < 4);
  CHECK(worst_offset < 0.12);
  // The tilted sections read the tube wider; about the lumen they read as on the axis.
  CHECK(widest > healthy * 1.004);
  CHECK(widest_centred == Approx(healthy).epsilon(0.002));
  // On the axis already, the sections stay where they are.
  for (size_t k = 0; k < b.points.size(); ++k)
    if (b.points[k].position_mm[0] > 10 && b.points[k].position_mm[0] < 20) {
      CHECK(std::hypot(centred.points[k].position_mm[1], centred.points[k].position_mm[2]) < 0.02);
      CHECK(tilt_deg(centred.points[k]) < 0.5);
    }
}

TEST_CASE("a centroid out of reach or out of the lumen is not used; a junction's section moves by its neighbours'", "[lumen][section]") {
  // A 3.2 mm tube along x (400 HU in -100 HU fat, its half level 150 HU at 1.6 mm); the
  // branch on its axis, r_local 2.5 mm; hand-made first-pass sections.
  const Volume<float> v = straight_scene(0.4, [](double, double y, double z) { return std::hypot(y, z) < 1.6 ? 400.0 : -100.0; });
  const Branch b = branch_along_x(2, 23, 2.5, [](double) { return 0.0; });
  std::vector<CrossSection> sections(b.points.size());
  for (size_t k = 0; k < sections.size(); ++k) {
    CrossSection& cs = sections[k];
    cs.lumen_hu = 400, cs.background_hu = -100, cs.calcium_hu = 600;
    cs.has_centroid = true;
    cs.centroid_mm = {b.points[k].position_mm[0], 0.5, 0};  // in the lumen
  }
  const size_t mid = b.points.size() / 2;
  auto moved_y = [&](const Branch& branch, const std::vector<CrossSection>& s, size_t k) {
    return lumen_centred_branch(v, branch, s, 3.0).points[k].position_mm[1];
  };
  CHECK(moved_y(b, sections, mid) == Approx(0.5).margin(1e-9));  // every offset 0.5 mm: moved by it
  // Within +-1 mm, centroids beyond r_local (3 mm off) or within it but in the fat (2 mm
  // off, the CT there ~-20 HU): not used, so the mean of the others' stays 0.5 mm.
  for (double off : {3.0, 2.0}) {
    std::vector<CrossSection> s = sections;
    for (size_t k = mid - 4; k <= mid + 4; ++k) s[k].centroid_mm[1] = off;
    CAPTURE(off);
    CHECK(moved_y(b, s, mid) == Approx(0.5).margin(1e-9));
  }
  // A section with masked rays (a junction's) has no centroid: its point moves by its
  // neighbours' offsets.
  std::vector<CrossSection> masked = sections;
  for (size_t k = mid - 2; k <= mid + 2; ++k) masked[k].masked_share = 0.25, masked[k].has_centroid = false;
  masked[mid - 8].centroid_mm[1] = masked[mid + 8].centroid_mm[1] = 0.9;  // 2 mm away: these count
  CHECK(moved_y(b, masked, mid) > 0.5);
  // A move that would leave the lumen is not made: one point 1 mm off the axis, every
  // centroid 1.2 mm off (in the lumen); its neighbours' offsets would take it to ~2.2 mm.
  Branch kinked = b;
  kinked.points[mid].position_mm[1] = 1.0;
  std::vector<CrossSection> high = sections;
  for (auto& cs : high) cs.centroid_mm[1] = 1.2;
  CHECK(moved_y(kinked, high, mid) == 1.0);
  CHECK(moved_y(kinked, high, mid + 4) == Approx(1.2).margin(0.1));  // the kink's own 0.2 mm offset pulls a little
}
