// The cross-sectional lumen area on tubes of known radius (methods/lumen/cross_section.h).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <tuple>

#include "framework/registry/registry.h"
#include "methods/lumen/cross_section.h"
#include "methods/lumen/lumen_profile.h"
#include "phantoms/imaging.h"
#include "tests/methods/lumen/tube_scene.h"

using namespace stenomap;
using stenomap::test::axis_branch;
using stenomap::test::straight_scene;

namespace {

CrossSectionParams section_defaults() {
  return LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {})).cross_section;
}

double median_diameter(const std::vector<CrossSection>& cs) {
  std::vector<double> d;
  for (size_t k = cs.size() / 3; k < 2 * cs.size() / 3; ++k) d.push_back(2 * std::sqrt(cs[k].area_mm2 / std::numbers::pi));
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

// A vessel of radius ro along x in -100 HU fat, narrowed over 4 mm around x = 12.6 mm to
// a lumen of radius rl by plaque of plaque_hu; blood 356 HU, 0.4 mm voxels, PSF psf.
Volume<float> narrowed_in_plaque(double ro, double rl, double plaque_hu, double psf) {
  return straight_scene(0.4, [&](double x, double y, double z) {
    const double d = std::hypot(y, z);
    return d < (std::abs(x - 12.6) < 2 ? rl : ro) ? 356.0 : d < ro ? plaque_hu : -100.0;
  }, psf);
}

}  // namespace

TEST_CASE("a tube in fat, beside a myocardium, and against calcium: the lumen diameter by area", "[lumen][section]") {
  const auto p = section_defaults();
  // (radius mm, tolerances in fat, beside a myocardium, beside calcium). The lowest
  // background within edge_margin_mm of the edge still holds ~2 % of the lumen's blur,
  // so a tube reads ~3 % narrow (the reference alike, so the degree keeps); the lumen
  // level of a blurred 1 mm tube is below its blood level, so it reads wide; beside
  // calcium, the blooming takes a small lumen's edge.
  for (auto [r, tol, tol_myo, tol_calcium] :
       {std::tuple{1.0, 0.08, 0.06, 0.22}, {1.5, 0.05, 0.07, 0.08}, {2.0, 0.05, 0.06, 0.08}}) {
    CAPTURE(r);
    auto fat = straight_scene(0.4, [&](double, double y, double z) { return std::hypot(y, z) < r ? 400.0 : -100.0; });
    CHECK(median_diameter(measure_cross_sections(fat, axis_branch(fat, r), p)) == Approx(2 * r).epsilon(tol));
    // Myocardium (100 HU) beyond a 0.3 mm layer of fat on one side: its level is not
    // the background of the lumen's edge.
    auto myo = straight_scene(0.4, [&](double, double y, double z) {
      return std::hypot(y, z) < r ? 400.0 : (y > r + 0.3 ? 100.0 : -100.0);
    });
    CHECK(median_diameter(measure_cross_sections(myo, axis_branch(myo, r), p)) == Approx(2 * r).epsilon(tol_myo));
    // A 0.8 mm calcification (750 HU) against a third of the lumen's circumference.
    auto cal = straight_scene(0.4, [&](double, double y, double z) {
      const double d = std::hypot(y, z);
      if (d < r) return 400.0;
      if (d < r + 0.8 && y > 0.5 * d) return 750.0;
      return -100.0;
    });
    const auto cs = measure_cross_sections(cal, axis_branch(cal, r), p);
    CHECK(median_diameter(cs) == Approx(2 * r).epsilon(tol_calcium));
    CHECK(cs[cs.size() / 2].calcium_mm2 > 0);
  }
}

TEST_CASE("non-calcified plaque is the background of a stenosed lumen's edge", "[lumen][section]") {
  // A 4 mm long narrowing of a 1.265 mm tube filled with 45 HU plaque, in -100 HU fat,
  // blood 356 HU, PSF 0.45 mm. Where the plaque is thicker than the PSF's reach, each
  // ray's background is the plaque and the area is the lumen's; a thinner plaque counts
  // in part, less than its contrast alpha = (P - B) / (L - B) would.
  const double ro = 1.265, alpha = 145.0 / 456;
  const auto p = section_defaults();
  for (double rl : {0.25, 0.5, 0.75}) {
    CAPTURE(rl);
    auto v = straight_scene(0.4, [&](double x, double y, double z) {
      const double d = std::hypot(y, z);
      return d < (std::abs(x - 12.6) < 2 ? rl : ro) ? 356.0 : d < ro ? 45.0 : -100.0;
    }, 0.45);
    const auto cs = measure_cross_sections(v, axis_branch(v, ro), p);
    const double al = M_PI * rl * rl, ao = M_PI * ro * ro, a = cs[cs.size() / 2].area_mm2;
    CHECK(std::abs(a - al) <= 0.2 * al + 0.05);
    CHECK(a < al + 0.5 * alpha * (ao - al));
    CHECK(cs[cs.size() / 2].calcium_mm2 == 0);
  }
}

TEST_CASE("a side branch is measured up to its origin: rays into the parent's lumen are masked", "[lumen][section]") {
  // Parent: radius 1.5 mm along x; side branch: radius 1 mm leaving it at 60 degrees at
  // x = 12 mm. Near the origin the side branch's rays towards the parent see its blood;
  // masked, the side branch is measured from 2.5 mm of arc (before: parent radius + own
  // radius + disc margin = 4 mm were not measured).
  const double rp = 1.5, rc = 1.0, c60 = 0.5, s60 = std::sqrt(3.0) / 2;
  auto v = straight_scene(0.4, [&](double x, double y, double z) {
    const double along = (x - 12) * c60 + y * s60;  // on the side branch's axis
    const double off = std::hypot((x - 12) - along * c60, y - along * s60, z);
    const bool in_child = along >= 0 && off < rc;
    return std::hypot(y, z) < rp || in_child ? 400.0 : -100.0;
  });
  Branch child;
  for (double s = 0; s <= 9.0; s += 0.25) child.points.push_back({{12 + s * c60, s * s60, 0}, {c60, s60, 0}, rc, s});
  NeighbourLumen parent;
  for (double x = 0; x <= 25; x += 0.25) parent.points_mm.push_back({x, 0, 0}), parent.radius_mm.push_back(rp);
  const auto p = section_defaults();
  const auto plain = measure_cross_sections(v, child, p), masked = measure_cross_sections(v, child, p, {parent});
  auto diameter = [](const CrossSection& cs) { return 2 * std::sqrt(cs.area_mm2 / std::numbers::pi); };
  for (size_t k = 0; k < child.points.size(); ++k) {
    const double s = child.points[k].arc_mm;
    CAPTURE(s, masked[k].masked_share);
    if (s < rp / s60) CHECK(masked[k].masked_share > 0.5);  // its centre lies in the parent's lumen
    if (s >= 2.5 && s <= 6) {
      CHECK(masked[k].masked_share <= 0.5);
      CHECK(diameter(masked[k]) == Approx(2 * rc).epsilon(0.05));
    }
    // 0.7 mm outside the parent's lumen the unmasked rays still take its blood (2.22 mm).
    if (std::abs(s - 2.5) < 1e-9) CHECK(diameter(plain[k]) > diameter(masked[k]) + 0.15);
  }
}

TEST_CASE("a parent is measured through a side branch's origin, on the side away from the branch", "[lumen][section]") {
  // Parent: radius 1.5 mm along x, narrowed to 0.9 mm over 10-14 mm; side branch: radius
  // 1 mm leaving its axis at 45 degrees at x = 12 mm, flat at its origin. With the
  // branch's points as a ball mask every ray near the origin is masked and the stenosis
  // goes unmeasured; split at the bisector between the two centrelines, the parent's
  // rays away from the branch measure it.
  const double rp = 1.5, rl = 0.9, rc = 1.0, c45 = std::sqrt(0.5);
  auto v = straight_scene(0.4, [&](double x, double y, double z) {
    const double along = (x - 12) * c45 + y * c45;
    const double off = std::hypot((x - 12) - along * c45, y - along * c45, z);
    const bool in_child = along >= 0 && off < rc;
    return std::hypot(y, z) < (std::abs(x - 12) < 2 ? rl : rp) || in_child ? 400.0 : -100.0;
  });
  NeighbourLumen child;
  for (double s = 0; s <= 9.0; s += 0.25) child.points_mm.push_back({12 + s * c45, s * c45, 0}), child.radius_mm.push_back(rc);
  const Branch parent = axis_branch(v, rp);
  const auto p = section_defaults();
  NeighbourLumen split = child;
  split.by_nearest_axis = true;
  const auto ball = measure_cross_sections(v, parent, p, {child}), by_axis = measure_cross_sections(v, parent, p, {split});
  const auto plain = measure_cross_sections(v, parent, p);
  auto diameter = [](const CrossSection& cs) { return 2 * std::sqrt(cs.area_mm2 / std::numbers::pi); };
  for (size_t k = 0; k < parent.points.size(); ++k) {
    const double x = parent.points[k].arc_mm;
    if (x < 11 || x > 13) continue;
    CAPTURE(x, ball[k].masked_share, by_axis[k].masked_share, diameter(plain[k]), diameter(by_axis[k]));
    if (std::abs(x - 12) <= 0.5) CHECK(ball[k].masked_share > 0.5);
    CHECK(by_axis[k].masked_share <= 0.5);
    CHECK(diameter(by_axis[k]) == Approx(2 * rl).epsilon(0.2));
    if (x >= 12) CHECK(diameter(plain[k]) > diameter(by_axis[k]) + 0.1);  // the branch's blood
  }
  // The PSF pass (local half edge) masks the same rays: a ray's neighbour search runs to
  // where it ended before, not to its half level. Sections, calcium flags and edge widths
  // stay; the areas stay within the pass's correction.
  auto again = by_axis;
  remeasure_sections(v, parent, p, 0.4, {split}, again);
  REQUIRE(again.size() == by_axis.size());
  for (size_t k = 0; k < again.size(); ++k) {
    CAPTURE(parent.points[k].arc_mm);
    CHECK(again[k].masked_share == by_axis[k].masked_share);
    CHECK(again[k].holds_calcium == by_axis[k].holds_calcium);
    CHECK(again[k].edge_width_mm == by_axis[k].edge_width_mm);
    CHECK(diameter(again[k]) == Approx(diameter(by_axis[k])).epsilon(0.15));
  }
}

TEST_CASE("with the scan's PSF a ray ends at its local half level: a plaque thinner than the edge margin is not lumen", "[lumen][section]") {
  // A 2.6 mm vessel (radius 1.3) in -100 HU fat, narrowed over 4 mm to a lumen of radius
  // rl by 45 HU plaque (or by nothing: fat); blood 356 HU (a low contrast, where the
  // plaque's share of it is largest), PSF 0.4 mm. At 60 % the plaque is 0.78 mm thick,
  // under edge_margin_mm (0.8): the lowest background of each ray lies in the fat beyond.
  auto p = section_defaults();
  p.plaque_ray_fraction = 0;  // the half edge alone (the plaque level: the next test)
  const double ro = 1.3, psf = 0.4;
  auto diameter_at = [&](double rl, double plaque_hu, bool local) {
    const auto v = narrowed_in_plaque(ro, rl, plaque_hu, psf);
    const Branch b = axis_branch(v, ro);
    auto cs = measure_cross_sections(v, b, p);
    if (local) remeasure_sections(v, b, p, psf, {}, cs);
    const auto& mid = cs[cs.size() / 2];
    return 2 * std::sqrt(mid.area_mm2 / std::numbers::pi);
  };
  p.local_half_edge = true;
  const double healthy = diameter_at(ro, -100, true);
  CAPTURE(healthy);
  CHECK(healthy == Approx(2 * ro).epsilon(0.04));
  // In plaque: 1.13 mm for a 1.04 mm lumen (1.22 at the background's lowest point), and
  // 1.41 for 1.30 (1.42), when written.
  {
    const double lowest = diameter_at(0.52, 45, false), local = diameter_at(0.52, 45, true);
    CAPTURE(lowest, local);
    CHECK(local == Approx(1.04).epsilon(0.1));
    CHECK(lowest > local + 0.06);
    CHECK(std::abs((1 - local / healthy) - 0.6) <= 0.05);
  }
  {
    const double lowest = diameter_at(0.65, 45, false), local = diameter_at(0.65, 45, true);
    CAPTURE(lowest, local);
    CHECK(local == Approx(1.30).epsilon(0.1));
    CHECK(local <= lowest);
  }
  // Narrowed in fat, a small lumen's blur reaches beyond edge_margin_mm; the half edge
  // and the blurred disc's tail read it nearer the truth: 1.05 mm for 1.2 (0.98), 1.35
  // for 1.5 (1.29), when written.
  for (double rl : {0.6, 0.75}) {
    CAPTURE(rl);
    const double lowest = diameter_at(rl, -100, false), local = diameter_at(rl, -100, true);
    CAPTURE(lowest, local);
    CHECK(std::abs(local - 2 * rl) < std::abs(lowest - 2 * rl));
    CHECK(local == Approx(2 * rl).epsilon(0.15));
  }
  // A lumen narrower than the blur never reaches its half level: integrated to its
  // background as before (0.87 mm for 0.78).
  CHECK(diameter_at(0.39, 45, true) == Approx(diameter_at(0.39, 45, false)));
  p.local_half_edge = false;
  CHECK(diameter_at(0.52, 45, true) == Approx(diameter_at(0.52, 45, false)));
}

TEST_CASE("a ray that ends well inside the vessel's radius has the plaque's level as its background", "[lumen][section]") {
  // The scene of the test above: a 2.6 mm vessel in -100 HU fat, narrowed over 4 mm to a
  // lumen of radius rl by plaque of plaque_hu, blood 356 HU, PSF 0.4 mm; measured with the
  // local half edge, each ray's background its lowest point (fat beyond a thin plaque) or,
  // where the ray ends inside plaque_ray_fraction of the local radius, plaque_hu (50).
  auto p = section_defaults();
  REQUIRE(p.plaque_hu == 50);
  REQUIRE(p.plaque_ray_fraction > 0);
  const double ro = 1.3, psf = 0.4, fraction = p.plaque_ray_fraction;
  auto diameter_at = [&](double rl, double plaque_hu, double f) {
    const auto v = narrowed_in_plaque(ro, rl, plaque_hu, psf);
    const Branch b = axis_branch(v, ro);
    p.plaque_ray_fraction = f;
    auto cs = measure_cross_sections(v, b, p);
    remeasure_sections(v, b, p, psf, {}, cs);
    const auto& mid = cs[cs.size() / 2];
    return 2 * std::sqrt(mid.area_mm2 / std::numbers::pi);
  };
  // A healthy vessel's rays end near its radius: the rule does not touch them.
  CHECK(diameter_at(ro, -100, fraction) == diameter_at(ro, -100, 0));
  // Plaque of 30-60 HU around lumens of 1.04 and 1.30 mm. The fat's level reads them
  // wide (45 HU: 1.13 and 1.41 mm, when written); the plaque's level reads them narrower,
  // and at this low contrast a little narrow (45 HU: 0.95 and 1.16 mm): the fat beyond a
  // plaque thinner than two PSF sigmas pulls the profile below (L + plaque_hu) / 2 early.
  for (double plaque : {30.0, 45.0, 60.0})
    for (double rl : {0.52, 0.65}) {
      const double fat = diameter_at(rl, plaque, 0), level = diameter_at(rl, plaque, fraction);
      CAPTURE(plaque, rl, fat, level);
      CHECK(fat > 2 * rl + 0.05);
      if (plaque == 30 && rl == 0.52) {
        // Darker plaque adds less to the blurred peak of this small lumen, which then
        // stays under (L + 50) / 2: the ray keeps its own background.
        CHECK(level == fat);
        continue;
      }
      CHECK(level < fat - 0.1);
      CHECK(level > 2 * rl - 0.18);
    }
  // The rule assumes plaque: a lumen narrowed by fat-dark plaque (-100 HU) reads
  // narrower with it than without (the price of the prior; docs/lumen-profile.md).
  CHECK(diameter_at(0.65, -100, fraction) < diameter_at(0.65, -100, 0));
}

TEST_CASE("noise's brightest speck in a thin vessel is not calcium; a calcification 1.5 mm long still is", "[lumen][section]") {
  // A 2 mm vessel (blood 400 HU, fat -100, PSF 0.45 mm): its blurred core is the lumen
  // level L, under the blood's own level, so noise of 30 HU crosses the calcium level
  // (L + 3 sigma) at a section here and there. Calcium over less than 0.75 mm of arc is
  // that noise, and its sections are measured as sections without calcium.
  const auto p = section_defaults();
  const double r = 1.0;
  auto scene = [&](bool calcified, uint64_t seed) {
    auto v = straight_scene(0.4, [&](double x, double y, double z) {
      const double d = std::hypot(y, z);
      if (d < r) return 400.0;
      if (calcified && std::abs(x - 12.6) < 0.75 && d < r + 0.6 && y > 0.5 * d) return 750.0;
      return -100.0;
    }, 0.45);
    phantoms::add_noise(v, 30, 0, seed);
    return v;
  };
  int specks = 0, sections = 0;
  for (uint64_t seed : {1, 2, 3, 4}) {
    const auto v = scene(false, seed);
    const Branch b = axis_branch(v, r);
    const auto cs = measure_cross_sections(v, b, p);
    for (size_t k = 8; k + 8 < cs.size(); ++k, ++sections) {
      specks += cs[k].holds_calcium;
      CAPTURE(seed, k);
      CHECK(cs[k].calcium_mm2 == 0);
      CHECK(2 * std::sqrt(cs[k].area_mm2 / std::numbers::pi) == Approx(2 * r).epsilon(0.3));
    }
  }
  CAPTURE(sections);
  CHECK(specks == 0);
  const auto v = scene(true, 1);
  const auto cs = measure_cross_sections(v, axis_branch(v, r), p);
  int calcium = 0;
  for (const auto& s : cs) calcium += s.holds_calcium;
  CHECK(calcium >= 6);  // 1.5 mm of arc, and more by the blur
  CHECK(cs[cs.size() / 2].holds_calcium);
}
