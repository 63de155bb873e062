#include "phantoms/coronary_anatomy.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "phantoms/centreline.h"
#include "phantoms/seeds.h"

namespace stenomap::phantoms {

namespace {

const HeartShell kHeart{Vec3(0, 60, 0), 50, 10, 100, 380};
constexpr double kLift = 1.2;  // fat between the epicardium and the vessel wall (mm)
const Vec3 kAortaAxis(0, -12, 0);
constexpr double kAortaRadius = 14;

struct Box {
  Vec3 lo, hi;
};

Box view_box(CoronaryView view) {
  switch (view) {
    case CoronaryView::Left:
      return {Vec3(-42, -12, -36), Vec3(6, 36, 18)};
    case CoronaryView::Right:
      return {Vec3(-6, -12, -40), Vec3(42, 36, 14)};
    case CoronaryView::Tree:
      return {Vec3(-42, -16, -40), Vec3(42, 36, 20)};
  }
  return {};
}

double radians(double deg) { return deg * std::numbers::pi / 180; }

// A point above the heart surface at azimuth a and elevation b (degrees), `lift` mm
// outside the epicardium.
Vec3 on_heart(double a_deg, double b_deg, double lift) {
  const double a = radians(a_deg), b = radians(b_deg);
  return kHeart.centre + (kHeart.radius_mm + lift) * Vec3(std::sin(a) * std::cos(b), -std::cos(a) * std::cos(b), std::sin(b));
}

struct VesselPlan {
  std::string name;
  double radius_start, radius_end, hu_start, hu_end;
  std::vector<std::array<double, 2>> path;  // (azimuth, elevation) control points, degrees
  std::vector<SegmentSpan> segments;
};

// A coronary: from `start` through the surface control points, the vessel centre kept
// one radius plus kLift above the epicardium, then made tortuous.
Tube coronary(const VesselPlan& plan, const Vec3& start, std::mt19937_64& rng) {
  std::vector<Vec3> controls{start};
  for (size_t i = 0; i < plan.path.size(); ++i) {
    const double f = plan.path.size() > 1 ? double(i) / (plan.path.size() - 1) : 0;
    const double radius = plan.radius_start + f * (plan.radius_end - plan.radius_start);
    controls.push_back(on_heart(plan.path[i][0], plan.path[i][1], kLift + radius));
  }
  Tube t;
  t.name = plan.name;
  t.centreline = make_tortuous(spline_through(controls), 0.6, 12, rng);
  t.radius_start = plan.radius_start;
  t.radius_end = plan.radius_end;
  t.hu_start = plan.hu_start;
  t.hu_end = plan.hu_end;
  t.segments = plan.segments;
  return t;
}

// The ostium of a coronary: inside the aorta, 9 mm from its axis towards `target`.
Vec3 ostium(const Vec3& target) {
  Vec3 d = target - kAortaAxis;
  d.z() = 0;
  return Vec3(kAortaAxis.x(), kAortaAxis.y(), target.z() + 1) + 9 * d.normalized();
}

Vec3 point_at(const Tube& t, double fraction) {
  return t.centreline[static_cast<size_t>(std::lround(fraction * (t.centreline.size() - 1)))];
}

std::vector<Tube> coronary_tree(uint64_t seed) {
  std::mt19937_64 rng(mix_seed(seed, 0xC0C0));
  std::vector<Tube> tubes;
  Tube aorta;
  aorta.name = "aorta";
  aorta.of_interest = false;
  aorta.centreline = straight_line(kAortaAxis + Vec3(0, 0, -70), kAortaAxis + Vec3(0, 0, 45));
  aorta.radius_start = aorta.radius_end = kAortaRadius;
  aorta.hu_start = 420;
  aorta.hu_end = 440;
  tubes.push_back(aorta);

  const std::array<double, 2> bifurcation{-16, 14};
  const Vec3 lm_end = on_heart(bifurcation[0], bifurcation[1], kLift + 2.2);
  Tube lm;
  lm.name = "LM";
  lm.centreline = straight_line(ostium(lm_end), lm_end);
  lm.radius_start = 2.4;
  lm.radius_end = 2.2;
  lm.hu_start = 425;
  lm.hu_end = 420;
  lm.segments = {{5, "LM", 0, 1}};
  tubes.push_back(lm);

  auto side_branch = [&](Tube t) {
    t.opens_from_parent = true;
    tubes.push_back(std::move(t));
  };
  const Tube lad = coronary({"LAD", 1.85, 1.05, 418, 360, {{-8, 4}, {-2, -8}, {2, -22}, {4, -34}},
                             {{6, "proximal LAD", 0, 0.3}, {7, "mid LAD", 0.3, 0.65}, {8, "distal LAD", 0.65, 1}}},
                            lm_end, rng);
  side_branch(lad);
  const Tube lcx = coronary({"LCX", 1.7, 1.1, 416, 365, {{-26, 10}, {-34, 2}, {-38, -10}, {-36, -20}},
                             {{11, "proximal LCX", 0, 0.45}, {13, "distal LCX", 0.45, 1}}},
                            lm_end, rng);
  side_branch(lcx);
  side_branch(coronary({"D1", 1.15, 0.8, 395, 355, {{6, -6}, {12, -12}, {16, -20}}, {{9, "D1", 0, 1}}},
                       point_at(lad, 0.3), rng));
  side_branch(coronary({"D2", 0.9, 0.7, 380, 350, {{8, -22}, {12, -30}}, {{10, "D2", 0, 1}}}, point_at(lad, 0.62), rng));
  side_branch(coronary({"OM1", 1.0, 0.7, 390, 350, {{-27, -6}, {-24, -18}, {-22, -28}}, {{12, "OM1", 0, 1}}},
                       point_at(lcx, 0.42), rng));

  const Vec3 rca_start = on_heart(20, 10, kLift + 1.9);
  tubes.push_back(coronary({"RCA", 1.95, 1.3, 428, 370, {{20, 10}, {28, 4}, {34, -8}, {32, -22}, {24, -34}},
                            {{1, "proximal RCA", 0, 0.33}, {2, "mid RCA", 0.33, 0.66}, {3, "distal RCA", 0.66, 1}}},
                           ostium(rca_start), rng));
  return tubes;
}

bool inside(const Box& b, const Vec3& p) {
  return (p.array() >= b.lo.array()).all() && (p.array() <= b.hi.array()).all();
}

// Cuts a vessel to its longest run of samples inside the box and re-expresses its
// segments as fractions of the remaining length. False when too little is left.
bool clip_to(const Box& box, Tube& t) {
  size_t best_from = 0, best_len = 0;
  for (size_t i = 0; i < t.centreline.size();) {
    if (!inside(box, t.centreline[i])) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < t.centreline.size() && inside(box, t.centreline[j])) ++j;
    if (j - i > best_len) best_from = i, best_len = j - i;
    i = j;
  }
  if (best_len * kCentrelineStep < 5) return false;
  const double n = t.centreline.size() - 1, from = best_from / n, to = (best_from + best_len - 1) / n;
  const double r0 = t.radius_start, r1 = t.radius_end, h0 = t.hu_start, h1 = t.hu_end;
  t.radius_start = r0 + from * (r1 - r0);
  t.radius_end = r0 + to * (r1 - r0);
  t.hu_start = h0 + from * (h1 - h0);
  t.hu_end = h0 + to * (h1 - h0);
  std::vector<Vec3> kept(t.centreline.begin() + best_from, t.centreline.begin() + best_from + best_len);
  auto remap = [&](double f) { return std::clamp((f - from) / (to - from), 0.0, 1.0); };
  std::vector<SegmentSpan> segments;
  for (auto s : t.segments) {
    s.from = remap(s.from);
    s.to = remap(s.to);
    if (s.to - s.from > 1e-6) segments.push_back(s);
  }
  t.segments = segments;
  t.centreline = kept;
  return true;
}

}  // namespace

const std::vector<std::string>& coronary_view_names() {
  static const std::vector<std::string> names{"left_coronary", "right_coronary", "coronary_tree"};
  return names;
}

CoronaryView coronary_view_from_name(const std::string& name) {
  if (name == "left_coronary") return CoronaryView::Left;
  if (name == "right_coronary") return CoronaryView::Right;
  if (name == "coronary_tree") return CoronaryView::Tree;
  throw std::out_of_range(name);
}

Scene coronary_scene(CoronaryView view, const std::array<double, 3>& spacing, uint64_t seed,
                     const std::optional<std::array<int64_t, 3>>& size) {
  Box box = view_box(view);
  Scene scene;
  scene.background_hu = -100;
  scene.heart = kHeart;
  scene.blobs = {{"left atrial appendage", on_heart(-30, 20, 6), Vec3(8, 6, 7), 390},
                 {"right atrium", on_heart(30, 14, 8), Vec3(10, 8, 8), 365}};
  for (int a = 0; a < 3; ++a) {
    const double centre = 0.5 * (box.lo[a] + box.hi[a]);
    scene.grid.spacing[a] = spacing[a];
    scene.grid.size[a] = size ? (*size)[a] : static_cast<int64_t>(std::ceil((box.hi[a] - box.lo[a]) / spacing[a]));
    box.lo[a] = centre - 0.5 * scene.grid.size[a] * spacing[a];
    box.hi[a] = centre + 0.5 * scene.grid.size[a] * spacing[a];
    scene.grid.origin[a] = box.lo[a] + 0.5 * spacing[a];
  }
  for (Tube& t : coronary_tree(seed))
    if (!t.of_interest || clip_to(box, t)) scene.tubes.push_back(std::move(t));
  return scene;
}

}  // namespace stenomap::phantoms
