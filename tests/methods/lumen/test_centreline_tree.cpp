// Centreline trees from lumen masks: a side branch cut off at its origin by a stenosis is
// bridged to its parent's side (a side bridge) when it is bright, faces the parent, is
// not a vessel that runs alongside, and its gap holds plaque, not fat.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "methods/lumen/centreline_tree.h"

using namespace stenomap;

namespace {

using Vec = std::array<double, 3>;

double distance(const Vec& a, const Vec& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

// Distance from p to the segment a-b.
double to_segment(const Vec& p, const Vec& a, const Vec& b) {
  Vec ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ap{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double t = std::clamp((ab[0] * ap[0] + ab[1] * ap[1] + ab[2] * ap[2]) / (ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]), 0.0, 1.0);
  return distance(p, {a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]});
}

struct Tube {
  Vec a, b;
  double radius, hu;
  bool lumen = true;  // false: in the CT only (plaque), not in the mask
};

struct Scene {
  Volume<uint8_t> mask;
  Volume<float> ct;
};

// 0.4 mm voxels; a voxel is lumen when its centre lies inside a lumen tube; the CT is the
// HU of the last tube it lies in (later tubes paint over earlier ones), -100 (fat) elsewhere.
Scene scene(const std::vector<Tube>& tubes) {
  Geometry g;
  g.size = {100, 80, 40};
  g.spacing = {0.4, 0.4, 0.4};
  Scene s{Volume<uint8_t>(g), Volume<float>(g)};
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const Vec p = g.to_physical({double(x), double(y), double(z)});
        s.ct(x, y, z) = -100.f;
        for (const Tube& t : tubes)
          if (to_segment(p, t.a, t.b) <= t.radius) {
            if (t.lumen) s.mask(x, y, z) = 1;
            s.ct(x, y, z) = static_cast<float>(t.hu);
          }
      }
  return s;
}

CentrelineParams params() {
  CentrelineParams p;
  p.min_branch_mm = 4;
  p.max_gap_mm = 10;
  p.smooth_mm = 0.6;
  p.step_mm = 0.25;
  p.side_bridge_min_hu = -100 + 0.75 * (400 + 100);      // lumen 400, tissue -100
  p.side_bridge_gap_min_hu = -100 + 0.3 * (400 + 100);  // the gap holds plaque, not fat
  p.bend_bridge_max_deg = 75;                           // the plugin's default
  p.tissue_hu = -100;
  p.lumen_hu = 400;
  return p;
}

int roots(const CentrelineTree& t) {
  int n = 0;
  for (const Branch& b : t.branches) n += b.parent < 0;
  return n;
}

// The parent runs along x at y = 14, z = 8 (radius 1.5 mm), for 29 mm. The side branch leaves it at
// x = 12 at 40 degrees; its first 4.5 mm (2.2 mm beyond the parent's surface) are cut.
const Vec kOrigin{12, 14, 8};
const Vec kSideDir{std::cos(40 * M_PI / 180), std::sin(40 * M_PI / 180), 0};
Vec along_side(double s) { return {kOrigin[0] + s * kSideDir[0], kOrigin[1] + s * kSideDir[1], kOrigin[2]}; }
const Tube kParent{{1, 14, 8}, {30, 14, 8}, 1.5, 400};
// The stenosed ostium's plaque fills the cut (in the CT, not the mask).
const Tube kOstialPlaque{kOrigin, along_side(4.5), 1.2, 90, false};

}  // namespace

TEST_CASE("a side branch cut off at its origin is bridged to its parent's side and joins its tree", "[lumen][centreline]") {
  const Scene s = scene({kOstialPlaque, kParent, {along_side(4.5), along_side(24), 0.9, 400}});
  const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), &s.ct);
  CHECK(t.bridges == 1);
  REQUIRE(roots(t) == 1);
  // The merged tree keeps the parent's root (one of its ends), not the side branch's end
  // (the end of its longest path, 34 mm from the parent's start against 29).
  const Vec root = t.branches[0].points.front().position_mm;
  CHECK(std::min(distance(root, kParent.a), distance(root, kParent.b)) < 2.0);
  // A branch ends at the side branch's far end and runs through the gap along its axis
  // (TEASAR makes the longer way from the root the first branch, here through the
  // junction into the side branch, so the side branch need not be a child).
  const Branch* side = nullptr;
  for (const Branch& b : t.branches)
    if (distance(b.points.back().position_mm, along_side(24)) < 1.5) side = &b;
  REQUIRE(side != nullptr);
  CHECK(side->bridged);
  for (double at : {3.0, 3.5, 4.5, 10.0}) {  // the gap: 2.3-3.6 mm (the cut tube's cap)
    double nearest = 1e9;
    for (const auto& pt : side->points) nearest = std::min(nearest, distance(pt.position_mm, along_side(at)));
    INFO("at " << at << " mm along the side branch");
    CHECK(nearest < 0.6);
  }
  // The parent stays whole: a branch of the tree covers both of its ends.
  bool start = false, end = false;
  for (const Branch& b : t.branches)
    for (const auto& pt : b.points) {
      start |= distance(pt.position_mm, kParent.a) < 1.5;
      end |= distance(pt.position_mm, kParent.b) < 1.5;
    }
  CHECK(start);
  CHECK(end);
}

TEST_CASE("no side bridge through fat, for a dim fragment, without the CT, or for a vessel that runs alongside", "[lumen][centreline]") {
  SECTION("a gap through fat: two vessels that only come near") {
    const Scene s = scene({kParent, {along_side(4.5), along_side(24), 0.9, 400}});
    const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), &s.ct);
    CHECK(t.bridges == 0);
    CHECK(roots(t) == 2);
  }
  SECTION("a fragment just above the lumen threshold (noise in the myocardium)") {
    const Scene s = scene({kOstialPlaque, kParent, {along_side(4.5), along_side(24), 0.9, 180}});
    const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), &s.ct);
    CHECK(t.bridges == 0);
    CHECK(roots(t) == 2);
  }
  SECTION("without the CT") {
    const Scene s = scene({kOstialPlaque, kParent, {along_side(4.5), along_side(24), 0.9, 400}});
    const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), nullptr);
    CHECK(t.bridges == 0);
    CHECK(roots(t) == 2);
  }
  SECTION("a parallel vessel 5 mm beside the parent, ending beside it") {
    // Its end at x = 18 points along -x; the parent lies within the 45 degree cone from
    // x <= 13, but where it is nearest it lies at 90 degrees. Soft tissue (90 HU) between
    // the two, so that only the facing rule can refuse the bridge.
    const Tube tissue{{2, 16.5, 8}, {20, 16.5, 8}, 2.5, 90, false};
    const Scene s = scene({tissue, kParent, {{18, 19, 8}, {30, 19, 8}, 0.9, 400}});
    const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), &s.ct);
    CHECK(t.bridges == 0);
    CHECK(roots(t) == 2);
  }
}

TEST_CASE("a bridge follows the occluded vessel's plaque where it bends away from the chord", "[lumen][centreline]") {
  // A vessel along x at y = 14 occluded from x = 12 to 20, its occluded part bent 1.5 mm
  // towards +y (plaque, 60 HU, in the CT only); the chord between the two ends runs
  // through fat at x = 16.
  const Tube before{{2, 14, 8}, {12, 14, 8}, 1.5, 400}, after{{20, 14, 8}, {36, 14, 8}, 1.5, 400};
  const Tube plaque1{{12, 14, 8}, {16, 15.5, 8}, 1.0, 60, false}, plaque2{{16, 15.5, 8}, {20, 14, 8}, 1.0, 60, false};
  const Scene s = scene({plaque1, plaque2, before, after});
  auto nearest_y_at_16 = [](const CentrelineTree& t) {
    double best = 1e9, y = 0;
    for (const Branch& b : t.branches)
      for (const auto& pt : b.points)
        if (std::abs(pt.position_mm[0] - 16) < best) best = std::abs(pt.position_mm[0] - 16), y = pt.position_mm[1];
    return y;
  };
  const CentrelineTree with_ct = extract_centrelines(s.mask, Volume<float>(), params(), &s.ct);
  REQUIRE(with_ct.bridges == 1);
  CHECK(roots(with_ct) == 1);
  // Inside the plaque (y 14.5-16.5 at x = 16; the cheapest path keeps to its inner side).
  CHECK(nearest_y_at_16(with_ct) == Approx(15.5).margin(0.9));
  // Without the CT the bridge is the chord, through the fat.
  const CentrelineTree chord = extract_centrelines(s.mask, Volume<float>(), params(), nullptr);
  REQUIRE(chord.bridges == 1);
  CHECK(nearest_y_at_16(chord) == Approx(14).margin(0.3));
}

TEST_CASE("a vessel that bends at its occlusion is bridged when its gap holds plaque", "[lumen][centreline]") {
  // A vessel along x to x = 14 (y = 14), occluded over ~7 mm of plaque (90 HU, in the CT
  // only) that turns towards +y, then along +y from (19, 19). As traced, the ends lie
  // 5.5 mm apart and point 68 and 48 degrees off their gap: beyond the plain rule's 45
  // (the gap is over 3 mm), within 75.
  const Tube before{{2, 14, 8}, {14, 14, 8}, 1.5, 400};
  auto after = [](double hu) { return Tube{{19, 19, 8}, {19, 27, 8}, 1.5, hu}; };
  const Tube plaque1{{14, 14, 8}, {17, 15.5, 8}, 1.2, 90, false}, plaque2{{17, 15.5, 8}, {19, 19, 8}, 1.2, 90, false};
  SECTION("plaque in the gap, both vessels bright: one tree, by the bend rule alone") {
    const Scene s = scene({plaque1, plaque2, before, after(400)});
    const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), &s.ct);
    CHECK(t.bridges == 1);
    CHECK(roots(t) == 1);
    CentrelineParams plain = params();
    plain.bend_bridge_max_deg = 45;  // no side bridge or plain bridge joins them
    const CentrelineTree without = extract_centrelines(s.mask, Volume<float>(), plain, &s.ct);
    CHECK(without.bridges == 0);
    CHECK(roots(without) == 2);
  }
  SECTION("fat in the gap: two vessels that only come near") {
    const Scene s = scene({before, after(400)});
    const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), &s.ct);
    CHECK(t.bridges == 0);
    CHECK(roots(t) == 2);
  }
  SECTION("fat in the gap, a wide structure's blood beside it: not plaque") {
    // Blood (400 HU, not in the mask: a wide structure's, as the coronary mask removes
    // them) 1 mm beside the gap. Read as the gap's level it passes for plaque; with the
    // distance to the wide structures it is left out.
    const Tube blood{{15.5, 14, 9.2}, {18.5, 17.2, 9.6}, 0.5, 400, false};
    const Scene s = scene({blood, before, after(400)});
    Volume<float> to_wide(s.mask.geometry(), 10.0f);
    for (int64_t z = 0; z < s.mask.nz(); ++z)
      for (int64_t y = 0; y < s.mask.ny(); ++y)
        for (int64_t x = 0; x < s.mask.nx(); ++x)
          if (to_segment(s.mask.geometry().to_physical({double(x), double(y), double(z)}), blood.a, blood.b) <= blood.radius + 0.4)
            to_wide(x, y, z) = 0;
    CHECK(extract_centrelines(s.mask, Volume<float>(), params(), &s.ct).bridges == 1);
    const CentrelineTree t = extract_centrelines(s.mask, to_wide, params(), &s.ct);
    CHECK(t.bridges == 0);
    CHECK(roots(t) == 2);
  }
  SECTION("a fragment just above the lumen threshold beyond the plaque") {
    const Scene s = scene({plaque1, plaque2, before, after(180)});
    const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), &s.ct);
    CHECK(t.bridges == 0);
  }
  SECTION("without the CT, only ends that point at each other") {
    const Scene s = scene({plaque1, plaque2, before, after(400)});
    const CentrelineTree t = extract_centrelines(s.mask, Volume<float>(), params(), nullptr);
    CHECK(t.bridges == 0);
  }
}

TEST_CASE("a CT on another grid than the mask is refused", "[lumen][centreline][bad-input]") {
  const Scene s = scene({kParent});
  Geometry other = s.ct.geometry();
  other.spacing[0] = 0.5;
  const Volume<float> ct(other);
  CHECK_THROWS_AS(extract_centrelines(s.mask, Volume<float>(), params(), &ct), std::invalid_argument);
  CHECK_NOTHROW(extract_centrelines(s.mask, Volume<float>(), params(), &s.ct));
}

TEST_CASE("a cross-section's normal follows the vessel's axis through an eccentric lesion, not the lumen's sideways shift",
          "[lumen][centreline]") {
  // A vessel along x (radius 1.8 mm) narrowed to half its diameter over 4 mm (cosine
  // profile), its lumen shifted by 0.6 (R - r) towards +y: the centreline follows the
  // lumen's centre, 0.54 mm aside at the lesion's centre, steepest (~23 degrees) on its
  // flanks. The chord over +-tangent_mm spans the lesion.
  Geometry g;
  g.size = {150, 40, 40};
  g.spacing = {0.2, 0.2, 0.2};
  Volume<uint8_t> mask(g);
  const double R = 1.8, s0 = 15, L = 4;
  auto shift = [&](double x, double& r) {
    const double u = (x - s0) / L;
    const double p = std::abs(u) < 0.5 ? 0.5 * (1 + std::cos(2 * M_PI * u)) : 0.0;
    r = R * (1 - 0.5 * p);
    return 0.6 * (R - r);
  };
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const Vec q = g.to_physical({double(x), double(y), double(z)});
        double r = 0;
        const double c = shift(q[0], r);
        if (std::hypot(q[1] - 4 - c, q[2] - 4) <= r) mask(x, y, z) = 1;
      }
  auto steepest_tilt = [&](double tangent_mm) {
    CentrelineParams p = params();
    p.tangent_mm = tangent_mm;
    const CentrelineTree t = extract_centrelines(mask, Volume<float>(), p);
    REQUIRE(t.branches.size() == 1);
    double tilt = 0, aside = 0;
    for (const auto& pt : t.branches[0].points) {
      if (std::abs(pt.position_mm[0] - s0) > L / 2) continue;
      tilt = std::max(tilt, std::acos(std::min(1.0, std::abs(pt.tangent[0]))) * 180 / M_PI);
      aside = std::max(aside, pt.position_mm[1] - 4);
    }
    CHECK(aside > 0.35);  // the centreline does follow the lumen
    return tilt;
  };
  const double one_step = steepest_tilt(0.25), chord = steepest_tilt(3);
  CAPTURE(one_step, chord);
  CHECK(one_step > 12);
  CHECK(chord < 6);
}

TEST_CASE("a branch that turns through a junction into another vessel is found; one that runs straight through is not",
          "[lumen][centreline]") {
  // A polyline branch sampled every 0.25 mm: `before` mm along +x to J = (0, 0, 0), then
  // 10 mm along `out`; a child of 10 mm from J along `side`.
  auto line = [](const Vec& from, const Vec& dir, double length, double s0, bool skip_first) {
    std::vector<CentrelinePoint> pts;
    for (int k = skip_first ? 1 : 0; k * 0.25 <= length + 1e-9; ++k)
      pts.push_back({{from[0] + 0.25 * k * dir[0], from[1] + 0.25 * k * dir[1], from[2] + 0.25 * k * dir[2]}, dir, 1.0,
                     s0 + 0.25 * k});
    return pts;
  };
  auto tree = [&](const Vec& out, const Vec& side, double before = 10) {
    CentrelineTree t;
    Branch parent;
    parent.points = line({-before, 0, 0}, {1, 0, 0}, before, 0, false);
    for (const auto& p : line({0, 0, 0}, out, 10, before, true)) parent.points.push_back(p);
    Branch child;
    child.id = 1;
    child.parent = 0;
    child.parent_point = static_cast<int>(std::lround(before / 0.25));
    child.points = line({0, 0, 0}, side, 10, 0, false);
    t.branches = {parent, child};
    return t;
  };
  auto dir = [](double deg) { return Vec{std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180), 0}; };
  // The branch turns 60 degrees into the side vessel; the child continues straight.
  const auto turning = turning_junctions(tree(dir(60), dir(0)), 2.0);
  REQUIRE(turning.size() == 1);
  CHECK(turning[0].first == 0);
  CHECK(turning[0].second == 40);
  // The branch runs straight on; the child leaves at 60 degrees (or at 90).
  CHECK(turning_junctions(tree(dir(0), dir(60)), 2.0).empty());
  CHECK(turning_junctions(tree(dir(0), {0, 0, 1}), 2.0).empty());
  // A bend of 30 degrees at J with the child leaving at 80 degrees the other way: the
  // branch's own arms are still the most nearly opposite pair.
  CHECK(turning_junctions(tree(dir(30), dir(-80)), 2.0).empty());
  // A bend of 20 degrees with the child straighter on (10 degrees the other way): the
  // child is the more nearly straight continuation, but a bend under 30 degrees is the
  // branch's own vessel (an LM whose LCX leaves a little straighter than its LAD).
  CHECK(turning_junctions(tree(dir(20), dir(-10)), 2.0).empty());
  CHECK(turning_junctions(tree(dir(40), dir(-10)), 2.0).size() == 1);
  // The branch's arm behind J: 1.5 mm of a 2 mm arm still decides, 0.75 mm does not.
  CHECK(turning_junctions(tree(dir(60), dir(0), 1.5), 2.0).size() == 1);
  CHECK(turning_junctions(tree(dir(60), dir(0), 0.75), 2.0).empty());
}
