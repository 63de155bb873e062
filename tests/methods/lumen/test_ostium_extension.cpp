// A tree's root carried back through the wide structures' margin to the ostium
// (methods/lumen/ostium_extension.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "framework/registry/registry.h"
#include "framework/volume/gaussian_blur.h"
#include "framework/volume/interpolate.h"
#include "methods/lumen/coronary_mask.h"
#include "methods/lumen/intensity_model.h"
#include "methods/lumen/lumen_profile.h"
#include "methods/lumen/ostium_extension.h"

using namespace stenomap;

namespace {

using Vec = std::array<double, 3>;

LumenProfileParams params(std::vector<std::string> set = {}) {
  set.push_back("psf_sigma_mm=0.4");
  return LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", set));
}

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

// Distance from x to the segment p + t u, t in [0, len].
double to_axis(const Vec& x, const Vec& p, const Vec& u, double len) {
  const double t = std::clamp(dot(sub(x, p), u), 0.0, len);
  return norm(sub(x, {p[0] + t * u[0], p[1] + t * u[1], p[2] + t * u[2]}));
}

// An aorta (radius 9 mm, along z, 400 HU) in fat (-100 HU); an LM (radius 2.2 mm) leaving
// it 50 degrees off its surface's normal, from a point 3 mm inside it, 16 mm long; and a
// tube (radius 1.2 mm) along z beside the aorta, 1.6 mm from its wall. 0.4 mm voxels,
// each the mean of 2^3 sub-samples, PSF 0.4 mm.
struct Scene {
  Volume<float> ct;
  Vec lm_start{6.0, 0.0, 0.0}, lm_dir{}, side{0, 0, 0};
  double lm_len = 16, lm_r = 2.2, side_r = 1.2;
};

Scene aorta_scene() {
  Scene s;
  const double a = 50 * M_PI / 180;
  s.lm_dir = {std::cos(a), std::sin(a), 0};
  s.side = {-(9 + 1.6 + s.side_r), 0, 0};
  Geometry g;
  g.spacing = {0.4, 0.4, 0.4};
  g.origin = {-16, -8, -10};
  g.size = {95, 65, 51};
  s.ct = Volume<float>(g);
  auto hu = [&](const Vec& x) {
    if (std::hypot(x[0], x[1]) < 9) return 400.0;
    if (to_axis(x, s.lm_start, s.lm_dir, s.lm_len) < s.lm_r) return 400.0;
    if (std::hypot(x[0] - s.side[0], x[1] - s.side[1]) < s.side_r && std::abs(x[2]) < 8) return 400.0;
    return -100.0;
  };
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        double acc = 0;
        for (int q = 0; q < 8; ++q)
          acc += hu({g.origin[0] + (x + 0.25 + 0.5 * (q & 1)) * 0.4 - 0.2, g.origin[1] + (y + 0.25 + 0.5 * ((q >> 1) & 1)) * 0.4 - 0.2,
                     g.origin[2] + (z + 0.25 + 0.5 * ((q >> 2) & 1)) * 0.4 - 0.2});
        s.ct(x, y, z) = static_cast<float>(acc / 8);
      }
  gaussian_blur(s.ct, 0.4);
  return s;
}

// The branch whose points lie along the LM (most of them within 1 mm of its axis).
const Branch* lm_branch(const LumenProfileResult& r, const Scene& s) {
  for (const Branch& b : r.tree.branches) {
    size_t near = 0;
    for (const auto& p : b.points) near += to_axis(p.position_mm, s.lm_start, s.lm_dir, s.lm_len) < 1.0;
    if (near * 2 > b.points.size() && b.points.size() > 10) return &b;
  }
  return nullptr;
}

// How far along the LM's axis a point lies, from its start inside the aorta.
double along_lm(const Vec& x, const Scene& s) { return dot(sub(x, s.lm_start), s.lm_dir); }

}  // namespace

TEST_CASE("an LM that leaves the aorta obliquely: its root is followed back along its lumen towards the ostium",
          "[lumen][ostium]") {
  const Scene s = aorta_scene();
  const LumenProfileResult on = detect_lesions(s.ct, params());
  const LumenProfileResult off = detect_lesions(s.ct, params({"root_to_ostium=false"}));
  const Branch* b_on = lm_branch(on, s);
  const Branch* b_off = lm_branch(off, s);
  REQUIRE(b_on != nullptr);
  REQUIRE(b_off != nullptr);
  // Where the LM's axis crosses the aorta's surface (|xy| = 9): t from x0 + t u.
  const double bq = dot(s.lm_start, s.lm_dir), cq = 6.0 * 6.0 - 81.0;
  const double ostium = -bq + std::sqrt(bq * bq - cq);
  const double start_on = along_lm(b_on->points.front().position_mm, s);
  const double start_off = along_lm(b_off->points.front().position_mm, s);
  CAPTURE(ostium, start_on, start_off, b_on->length_mm(), b_off->length_mm());
  // Without it the tree starts beyond the ostium by the margin, taken obliquely (when
  // written: 1.40 mm); with it within 0.6 mm of the ostium (0.45 mm), not inside the aorta.
  CHECK(start_off > ostium + 1.0);
  CHECK(start_on < ostium + 0.6);
  CHECK(start_on < start_off - 0.8);
  CHECK(std::hypot(b_on->points.front().position_mm[0], b_on->points.front().position_mm[1]) > 9.0 - 1e-6);
  // The added points run in the LM's lumen, and the arc is continuous from 0.
  CHECK(b_on->points.front().arc_mm == 0);
  for (size_t k = 0; k + 1 < b_on->points.size(); ++k) {
    CHECK(b_on->points[k + 1].arc_mm > b_on->points[k].arc_mm);
    CHECK(b_on->points[k + 1].arc_mm - b_on->points[k].arc_mm < 0.5);
  }
  for (const auto& p : b_on->points)
    if (along_lm(p.position_mm, s) < start_off) CHECK(to_axis(p.position_mm, s.lm_start, s.lm_dir, s.lm_len) < s.lm_r);
  CHECK(b_on->length_mm() > b_off->length_mm() + 0.8);
}

TEST_CASE("a vessel beside the aorta, not leaving it, is not extended", "[lumen][ostium]") {
  const Scene s = aorta_scene();
  const LumenProfileResult on = detect_lesions(s.ct, params());
  const LumenProfileResult off = detect_lesions(s.ct, params({"root_to_ostium=false"}));
  auto beside = [&](const LumenProfileResult& r) -> const Branch* {
    for (const Branch& b : r.tree.branches)
      if (!b.points.empty() && std::hypot(b.points[b.points.size() / 2].position_mm[0] - s.side[0],
                                          b.points[b.points.size() / 2].position_mm[1] - s.side[1]) < 1.0)
        return &b;
    return nullptr;
  };
  const Branch* b_on = beside(on);
  const Branch* b_off = beside(off);
  REQUIRE(b_on != nullptr);
  REQUIRE(b_off != nullptr);
  CHECK(b_on->points.size() == b_off->points.size());
  CHECK(b_on->length_mm() == Approx(b_off->length_mm()));
}

namespace {

// A branch along the segment p + t u, t in [t0, t1], every 0.25 mm; the first point's
// radius that of a root's cut face, the others r.
Branch straight_branch(const Vec& p, const Vec& u, double t0, double t1, double r) {
  Branch b;
  for (double t = t0; t <= t1 + 1e-9; t += 0.25) {
    CentrelinePoint c;
    c.position_mm = {p[0] + t * u[0], p[1] + t * u[1], p[2] + t * u[2]};
    c.tangent = u;
    c.radius_mm = b.points.empty() ? 0.4 : r;
    c.arc_mm = t - t0;
    b.points.push_back(c);
  }
  return b;
}

}  // namespace

TEST_CASE("extend_roots_to_ostia: children follow their parent's points; a junction or a vessel beside the aorta is not extended",
          "[lumen][ostium]") {
  const Scene s = aorta_scene();
  const LumenProfileParams p = params();
  const IntensityModel model = estimate_intensity_model(s.ct, p.intensity);
  const CoronaryMask mask = coronary_mask(s.ct, model, p.mask);
  REQUIRE(!mask.to_wide_mm.empty());
  // Signed: negative in the aorta's margin and beyond, within the cores' reach at most -1 mm.
  CHECK(sample_linear(mask.to_wide_mm, {0, 0, 0}) < -kWideMarginMm);
  CHECK(sample_linear(mask.to_wide_mm, {8.5, 0, 0}) <= 0);
  // The LM from 3.1 mm beyond the ostium (t 7, where the mask's margin ends 0.75 mm
  // behind it), with a side branch at its point 20 (5 mm along).
  auto lm_tree = [&](int child_at) {
    CentrelineTree tree;
    tree.branches.push_back(straight_branch(s.lm_start, s.lm_dir, 7.0, 15.0, s.lm_r));
    Branch child = straight_branch(tree.branches[0].points[static_cast<size_t>(child_at)].position_mm, {0, 0, 1}, 0, 4, 1.0);
    child.id = 1, child.parent = 0, child.parent_point = child_at;
    tree.branches.push_back(child);
    return tree;
  };
  CentrelineTree tree = lm_tree(20);
  const Vec at20 = tree.branches[0].points[20].position_mm;
  const auto added = extend_roots_to_ostia(tree, s.ct, mask.to_wide_mm, model.threshold_hu, 0.25, 3.0);
  REQUIRE(added.size() == 2);
  CAPTURE(added[0]);
  CHECK(added[0] >= 4);  // at least 1 mm back towards the ostium
  CHECK(added[1] == 0);  // not a root
  const Branch& lm = tree.branches[0];
  CHECK(tree.branches[1].parent_point == 20 + static_cast<int>(added[0]));
  CHECK(norm(sub(lm.points[static_cast<size_t>(tree.branches[1].parent_point)].position_mm, at20)) < 1e-9);
  CHECK(along_lm(lm.points.front().position_mm, s) < 7.0 - 0.9);
  CHECK(sample_linear(mask.to_wide_mm, lm.points.front().position_mm) > -kWideMarginMm);  // not in the aorta's reach
  for (size_t k = 1; k < lm.points.size(); ++k) CHECK(lm.points[k].arc_mm - lm.points[k - 1].arc_mm == Approx(0.25).margin(0.01));
  // A child leaving 0.75 mm from the root: the root is a junction.
  CentrelineTree junction = lm_tree(3);
  CHECK(extend_roots_to_ostia(junction, s.ct, mask.to_wide_mm, model.threshold_hu, 0.25, 3.0)[0] == 0);
  // The tube beside the aorta, rooted halfway along it: every step keeps its distance.
  CentrelineTree beside;
  beside.branches.push_back(straight_branch({s.side[0], s.side[1], 0}, {0, 0, 1}, 0, 6, s.side_r));
  CHECK(extend_roots_to_ostia(beside, s.ct, mask.to_wide_mm, model.threshold_hu, 0.25, 3.0)[0] == 0);
}
