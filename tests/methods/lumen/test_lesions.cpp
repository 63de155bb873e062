// The reference diameter and the lesions of one branch's profile (methods/lumen/lesions.h),
// on synthetic diameter profiles: no CT, only the cross-sections' areas.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include "methods/lumen/lesions.h"

using namespace stenomap;

namespace {

// A straight branch along x, a point every `step` mm, its sections' areas from d(arc).
struct Profile {
  Branch branch;
  std::vector<CrossSection> sections;
};

Profile straight_branch(double length_mm, double step, const std::function<double(double)>& diameter) {
  Profile p;
  for (double s = 0; s <= length_mm + 1e-9; s += step) {
    CentrelinePoint cp;
    cp.position_mm = {s, 0, 0};
    cp.tangent = {1, 0, 0};
    cp.arc_mm = s;
    cp.radius_mm = 0.5 * diameter(s);
    p.branch.points.push_back(cp);
    CrossSection cs;
    cs.area_mm2 = M_PI * 0.25 * diameter(s) * diameter(s);
    p.sections.push_back(cs);
  }
  return p;
}

LesionParams params() {
  LesionParams p;
  p.reference_window_mm = 8, p.healthy_drop = 0.12, p.degree_smooth_mm = 0.3;
  p.run_threshold = 0.25, p.merge_gap_mm = 1, p.min_degree = 0.3, p.end_margin_mm = 1;
  p.significant_degree = 0.45, p.max_masked_share = 0.5;
  return p;
}

// A cosine narrowing of `depth` (fraction of the diameter) over [from, to] mm.
double narrowing(double s, double from, double to, double depth) {
  if (s < from || s > to) return 0;
  return depth * 0.5 * (1 - std::cos(2 * M_PI * (s - from) / (to - from)));
}

}  // namespace

TEST_CASE("a tapering branch's reference follows its taper, and its mid-branch lesion reads its degree", "[lumen]") {
  // 4 mm tapering to 3 mm over 40 mm; a 60 % narrowing centred at 20 mm.
  const auto d = [](double s) { return (4.0 - s / 40.0) * (1 - narrowing(s, 17, 23, 0.6)); };
  Profile pr = straight_branch(40, 0.25, d);
  const BranchProfile bp = branch_profile(pr.branch, pr.sections, 0, {}, params(), 0);
  for (size_t k = 0; k < bp.reference_mm.size(); ++k) {
    const double s = pr.branch.points[k].arc_mm;
    if (s < 1 || s > 39) continue;
    INFO("arc " << s);
    // Within 1.5 %: a lesion's flanks narrower by under healthy_drop fit the reference.
    CHECK(bp.reference_mm[k] == Approx(4.0 - s / 40.0).margin(0.06));
  }
  const auto lesions = find_lesions(pr.branch, bp, params());
  REQUIRE(lesions.size() == 1);
  CHECK(lesions[0].centre_arc_mm == Approx(20).margin(0.3));
  CHECK(lesions[0].degree == Approx(0.6).margin(0.03));
  CHECK(lesions[0].significant);
}

TEST_CASE("a lesion at a branch's start: the reference is not extrapolated beyond the healthy points", "[lumen]") {
  // A 4 mm vessel whose first 4 mm hold a 70 % narrowing (an ostial lesion, its centre at
  // 2 mm). A local linear fit over the healthy points of [0, 8] mm, extrapolated to the
  // start along the lesion's distal flank, read 2-3 mm there; held at the nearest healthy
  // point's fit it stays within 4 % of the vessel's 4 mm (the flank narrower by under
  // healthy_drop fits the reference and pulls it down a little).
  const auto d = [](double s) { return 4.0 * (1 - narrowing(s, -2, 6, 0.7)); };
  Profile pr = straight_branch(30, 0.25, d);
  const BranchProfile bp = branch_profile(pr.branch, pr.sections, 0, {}, params(), 0);
  for (size_t k = 0; k < bp.reference_mm.size(); ++k) {
    if (!bp.measurable[k]) continue;  // the end margins
    INFO("arc " << pr.branch.points[k].arc_mm);
    CHECK(bp.reference_mm[k] == Approx(4.0).margin(0.16));
  }
  const auto lesions = find_lesions(pr.branch, bp, params());
  REQUIRE(lesions.size() == 1);
  CHECK(lesions[0].reference_diameter_mm == Approx(4.0).margin(0.16));
  // Its deepest point (2 mm) lies beyond the 1 mm end margin, so the degree is read there.
  CHECK(lesions[0].degree == Approx(0.7).margin(0.03));
  CHECK(lesions[0].significant);
}

TEST_CASE("a run at a branch's end is its distal end, unless the branch ends at a wide structure (an ostium)",
          "[lumen]") {
  // A 3.6 mm vessel narrowed by 60 % over its last 5 mm and measured up to 2 mm before its
  // end (the end margin): no healthy point after the run.
  const auto d = [](double s) { return 3.6 * (1 - narrowing(s, 23, 31, 0.6)); };
  Profile pr = straight_branch(29, 0.25, d);
  BranchProfile bp = branch_profile(pr.branch, pr.sections, 0, {}, params(), 0);
  CHECK(find_lesions(pr.branch, bp, params()).empty());  // a distal taper or cap
  bp.ends_at_wide = true;  // the tree was rooted elsewhere and reaches the aorta here
  const auto lesions = find_lesions(pr.branch, bp, params());
  REQUIRE(lesions.size() == 1);
  CHECK(lesions[0].centre_arc_mm > 26);
  CHECK(lesions[0].degree > 0.45);
}

TEST_CASE("a junction zone is where a section's rays reach a neighbour's lumen, and its blur beside", "[lumen]") {
  Profile pr = straight_branch(30, 0.25, [](double) { return 3.0; });
  const std::vector<uint8_t> none = junction_zone(pr.branch, pr.sections, 0.5);
  CHECK(std::count(none.begin(), none.end(), 1) == 0);
  for (size_t k = 0; k < pr.sections.size(); ++k) {
    const double s = pr.branch.points[k].arc_mm;
    if (s >= 10 - 1e-9 && s <= 12 + 1e-9) pr.sections[k].masked_share = 0.3;
  }
  const std::vector<uint8_t> zone = junction_zone(pr.branch, pr.sections, 0.5);
  REQUIRE(zone.size() == pr.branch.points.size());
  for (size_t k = 0; k < zone.size(); ++k) {
    const double s = pr.branch.points[k].arc_mm;
    INFO("arc " << s);
    CHECK(bool(zone[k]) == (s >= 9.5 - 1e-9 && s <= 12.5 + 1e-9));
  }
  // At the branch's ends: its first and last sections masked (a side branch's start in
  // its parent, a branch that ends in another's lumen).
  Profile ends = straight_branch(10, 0.25, [](double) { return 3.0; });
  ends.sections.front().masked_share = ends.sections.back().masked_share = 0.2;
  const std::vector<uint8_t> end_zone = junction_zone(ends.branch, ends.sections, 0.5);
  for (size_t k = 0; k < end_zone.size(); ++k) {
    const double s = ends.branch.points[k].arc_mm;
    INFO("arc " << s);
    CHECK(bool(end_zone[k]) == (s <= 0.5 + 1e-9 || s >= 9.5 - 1e-9));
  }
  CHECK(std::count(end_zone.begin(), end_zone.end(), 1) == 6);
}

TEST_CASE("a short LM with a lesion at its root fits its reference to the healthy sections before the bifurcation",
          "[lumen]") {
  // test9_02's LM as the detector sees it: 4.5 mm from the aorta to the bifurcation at
  // 11 mm, a 50 % narrowing over its first 4 mm, the LCX's lumen reached by the rays of
  // the sections over 7-11 mm, which read wide there (5.4 mm, the phantom's flare at the
  // bifurcation), then the LAD at 3.2 mm. The LCX's radius taken at its start inside the
  // LM's lumen (~2.3 mm) made a zone of radius + 0.5 mm around its origin at ~8 mm, from
  // 5.2 mm on: the LM's healthy sections from there did not fit the reference, and the
  // lesion's flank set it.
  const auto d = [](double s) {
    const double healthy = s < 7 ? 4.5 : s <= 11 ? 5.4 : 3.2;
    return healthy * (1 - narrowing(s, -0.5, 4.5, 0.5));
  };
  Profile pr = straight_branch(30, 0.25, d);
  for (size_t k = 0; k < pr.sections.size(); ++k) {
    const double s = pr.branch.points[k].arc_mm;
    if (s >= 7 && s <= 11) pr.sections[k].masked_share = 0.3;
  }
  const std::vector<uint8_t> zone = junction_zone(pr.branch, pr.sections, 0.5);
  for (size_t k = 0; k < zone.size(); ++k) {
    const double s = pr.branch.points[k].arc_mm;
    INFO("arc " << s);
    CHECK(bool(zone[k]) == (s >= 6.5 && s <= 11.5));
  }
  const BranchProfile bp = branch_profile(pr.branch, pr.sections, 0, zone, params(), 0);
  const auto lesions = find_lesions(pr.branch, bp, params());
  REQUIRE(!lesions.empty());
  CHECK(lesions[0].centre_arc_mm == Approx(2).margin(0.3));
  // Within 6 %: with 2.5 mm of healthy LM, the lesion's distal flank, narrower by under
  // healthy_drop, tilts the local linear fit down at its nearest healthy point (4.28 mm).
  CHECK(lesions[0].reference_diameter_mm == Approx(4.5).margin(0.27));
  CHECK(lesions[0].degree == Approx(0.5).margin(0.05));
  CHECK(lesions[0].significant);
}

TEST_CASE("a turning junction's corner points are not measured and hold no lesion", "[lumen]") {
  // A 3 mm vessel whose sections at 12.5-17.5 mm read up to 50 % narrow (a corner's cut
  // walls, or anything else): marked kCornerPoint there, those points are not measured, their
  // degree is 0, no lesion is listed, and the reference is fitted without them.
  const auto d = [](double s) { return 3.0 * (1 - narrowing(s, 12.5, 17.5, 0.5)); };
  Profile pr = straight_branch(30, 0.25, d);
  std::vector<uint8_t> junction(pr.branch.points.size(), 0);
  for (size_t k = 0; k < junction.size(); ++k)
    if (std::abs(pr.branch.points[k].arc_mm - 15) <= 2.5) junction[k] = kCornerPoint;
  const BranchProfile marked = branch_profile(pr.branch, pr.sections, 0, junction, params(), 0);
  for (size_t k = 0; k < junction.size(); ++k) {
    if (!junction[k]) continue;
    CHECK(marked.measurable[k] == 0);
    CHECK(marked.degree[k] == 0);
  }
  CHECK(find_lesions(pr.branch, marked, params()).empty());
  for (size_t k = 0; k < junction.size(); ++k)
    if (marked.measurable[k]) CHECK(marked.reference_mm[k] == Approx(3.0).margin(0.03));
  // Without the marks the same profile holds its 50 % lesion.
  const BranchProfile plain = branch_profile(pr.branch, pr.sections, 0, {}, params(), 0);
  const auto lesions = find_lesions(pr.branch, plain, params());
  REQUIRE(lesions.size() == 1);
  CHECK(lesions[0].degree == Approx(0.5).margin(0.03));
}
