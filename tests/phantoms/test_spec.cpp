// Spec files: what they can say (helices, splines, bifurcations, tubes, blobs, a heart)
// and clear file:line errors for what they must not.
#include <catch2/catch.hpp>

#include <queue>
#include <set>

#include "framework/util/error.h"
#include "phantoms/phantom.h"
#include "phantoms/spec.h"
#include "tests/phantoms/lumen_measure.h"
#include "tests/support.h"

using namespace stenomap;

namespace {

// The message of the usage error parse_spec throws for `text`.
std::string spec_error(const std::string& text) {
  try {
    phantoms::parse_spec(text, "bad.yaml", 1);
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::Usage);
    return e.what();
  }
  FAIL("no error for:\n" << text);
  return "";
}

const std::string kGrid = "name: t\nsize: [60, 60, 40]\nspacing: [0.4, 0.4, 0.5]\n";

// Connected components (26-neighbourhood) of a mask.
int components(const Volume<uint8_t>& m) {
  std::vector<uint8_t> seen(m.voxels(), 0);
  int count = 0;
  for (size_t start = 0; start < m.voxels(); ++start) {
    if (!m[start] || seen[start]) continue;
    ++count;
    std::queue<size_t> q;
    q.push(start);
    seen[start] = 1;
    while (!q.empty()) {
      const size_t i = q.front();
      q.pop();
      const int64_t x = i % m.nx(), y = (i / m.nx()) % m.ny(), z = i / (m.nx() * m.ny());
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!m.inside(x + dx, y + dy, z + dz)) continue;
            const size_t j = m.index(x + dx, y + dy, z + dz);
            if (m[j] && !seen[j]) seen[j] = 1, q.push(j);
          }
    }
  }
  return count;
}

}  // namespace

TEST_CASE("a spec error names the file, line and column and what was expected", "[phantoms][spec]") {
  CHECK_THAT(spec_error(kGrid + "colour: red\n"), Catch::Contains("bad.yaml:4:1") && Catch::Contains("unknown key 'colour'"));
  CHECK_THAT(spec_error(kGrid + "imaging: {nosie_hu: 3}\n"), Catch::Contains("did you mean 'noise_hu'"));
  const std::string vessel = kGrid + "vessels:\n  - name: v\n    centreline: {type: straight, from: [5, 12, 0], to: [5, 12, 19]}\n";
  CHECK_THAT(spec_error(vessel + "stenoses:\n  - {vessel: v, obstruction: 1.3}\n"),
             Catch::Contains("bad.yaml:8:30") && Catch::Contains("'obstruction' must be in [0, 1], got 1.3"));
  CHECK_THAT(spec_error(vessel + "stenoses:\n  - {vessel: w, obstruction: 0.5}\n"), Catch::Contains("unknown vessel 'w'"));
  CHECK_THAT(spec_error(vessel + "stenoses:\n  - {vessel: v, obstruction: 0.5, at: 0.02, length_mm: 6}\n"),
             Catch::Contains("does not fit"));
  // A branch leaving a trunk (radius 1.6 mm) at 60 degrees is inside the trunk's lumen
  // for its first 1.6 / sin 60 = 1.85 mm of 11.9: a stenosis centred there narrows nothing.
  const std::string fork = kGrid +
                           "vessels:\n  - name: trunk\n    centreline: {type: straight, from: [0, 6, 6], to: [23.7, 6, 6]}\n"
                           "    radius_mm: 1.6\n  - name: branch\n    parent: trunk\n    parent_at: 0.5\n"
                           "    centreline: {type: straight, to: [17.85, 16.26, 6]}\n    radius_mm: 1.2\n";
  CHECK_THAT(spec_error(fork + "stenoses:\n  - {vessel: branch, at: 0.1, obstruction: 0.6, length_mm: 2}\n"),
             Catch::Contains("bad.yaml:14:5") && Catch::Contains("lies inside another vessel's lumen") &&
                 Catch::Contains("leaves 1.9 mm along") && Catch::Contains("expected 'at' >= 0.160"));
  CHECK_NOTHROW(phantoms::parse_spec(fork + "stenoses:\n  - {vessel: branch, at: 0.3, obstruction: 0.6, length_mm: 2}\n", "ok.yaml", 1));
  CHECK_THAT(spec_error(kGrid + "vessels:\n  - name: v\n    centreline: {type: straight, from: [5, 12, 0], to: [5, 40, 10]}\n"),
             Catch::Contains("bad.yaml:6:17") && Catch::Contains("leaves the volume"));
  CHECK_THAT(spec_error("name: t\ntemplate: left_coronary\nsize: [10, 10, 10]\n"), Catch::Contains("fixed by the template"));
  CHECK_THAT(spec_error("name: t\ntemplate: left_coronery\n"), Catch::Contains("must be one of left_coronary"));
  CHECK_THAT(spec_error(kGrid + "plaque: {calcium_hu: 100}\n"), Catch::Contains("calcium_hu"));
  CHECK_THAT(spec_error("name: t\nsize: [10, 10\n"), Catch::Contains("bad.yaml:"));
  CHECK_THAT(spec_error("datasets:\n  - " + std::string("name: a\n    size: [5, 5, 5]\n  - name: a\n    size: [5, 5, 5]\n")),
             Catch::Contains("two datasets are named 'a'"));
}

TEST_CASE("a spec can give helices, splines, a bifurcation, a neighbour tube, blobs and a heart shell", "[phantoms][spec]") {
  test::TempDir t;
  test::write_file(t / "tree.yaml", R"(name: tree
size: [100, 100, 80]
spacing: [0.35, 0.35, 0.45]
heart: {centre: [17.5, 80, 18], radius_mm: 50, wall_mm: 10}
blobs:
  - {name: chamber, centre: [28, 8, 28], radius_mm: [5, 4, 4], hu: 380}
tubes:
  - name: aorta
    centreline: {type: straight, from: [-5, -5, 0], to: [-5, -5, 36]}
    radius_mm: 13
    lumen_hu: 430
vessels:
  - name: trunk
    centreline: {type: spline, points: [[6, 6, 30], [12, 14, 24], [17, 18, 16]]}
    radius_mm: [2.0, 1.7]
    segments: [{id: 5, name: trunk proximal, to: 0.5}, {id: 6, name: trunk distal}]
  - name: branch
    parent: trunk
    centreline: {type: helix, axis: [0, 0, -1], radius_mm: 4, pitch_mm: 6, turns: 1.2}
    radius_mm: [1.5, 1.2]
  - name: side
    parent: trunk
    parent_at: 0.4
    centreline: {type: tortuous, to: [30, 14, 10], amplitude_mm: 0.8}
    radius_mm: 1.1
stenoses:
  - {vessel: trunk, segment: 6, at: 0.5, obstruction: 0.7, length_mm: 3, plaque: calcified}
  - {vessel: branch, at: 0.5, obstruction: 0.3, length_mm: 4, eccentricity: 0.5}
)");
  const auto d = generate_phantoms(t / "tree.yaml", 1).front();
  CHECK(components(d.vessel) == 1);  // the branches leave the trunk's lumen
  std::set<int> ids(d.segments.begin(), d.segments.end());
  CHECK(ids == std::set<int>{0, 5, 6, 7, 8});  // named trunk segments, default ids for the branches
  CHECK(d.meta["stenoses"][0]["segment"] == 6);
  CHECK(d.meta["stenoses"][0]["label"] == 1);
  CHECK(d.meta["stenoses"][1]["label"] == 0);
  CHECK(d.meta["vessels"].size() == 4);
  CHECK(d.meta["vessels"][0]["of_interest"] == false);
  // The aorta is bright but not in the vessel mask.
  CHECK(d.image(0, 0, 40) > 300);
  CHECK(d.vessel(0, 0, 40) == 0);
}

TEST_CASE("contrast_hu rescales the enhancement of the whole blood pool", "[phantoms][spec]") {
  const auto plain = phantoms::parse_spec("name: a\ntemplate: left_coronary\n", "a.yaml", 1).front();
  const auto low = phantoms::parse_spec("name: a\ntemplate: left_coronary\ncontrast_hu: 340\n", "a.yaml", 1).front();
  REQUIRE(plain.tubes.size() == low.tubes.size());
  // The aorta (420 to 440 HU, mean 430) becomes 340 HU on average; 40 HU blood is the fixed point.
  CHECK((low.tubes[0].hu_start + low.tubes[0].hu_end) / 2 == Approx(340));
  for (size_t i = 0; i < plain.tubes.size(); ++i)
    CHECK(low.tubes[i].hu_start - 40 == Approx((plain.tubes[i].hu_start - 40) * 300 / 390));
  CHECK(low.heart->cavity_hu < plain.heart->cavity_hu);
  CHECK(low.heart->myocardium_hu == plain.heart->myocardium_hu);
  CHECK(low.blobs[0].hu < plain.blobs[0].hu);
}

TEST_CASE("a calcium nodule brightens the wall beside the lumen and changes neither the vessel mask nor the truth",
          "[phantoms][spec]") {
  test::TempDir t;
  const std::string base = R"(name: tube
size: [40, 40, 60]
spacing: [0.4, 0.4, 0.5]
imaging: {noise_hu: 0, blur_mm: 0}
vessels:
  - name: V
    centreline: {type: straight, from: [8, 8, 1], to: [8, 8, 29]}
    radius_mm: 1.5
    segments: [{id: 1, name: V}]
stenoses:
  - {vessel: V, at: 0.3, obstruction: 0.6, length_mm: 4}
)";
  test::write_file(t / "plain.yaml", base);
  test::write_file(t / "nodule.yaml", base + "calcium_nodules:\n  - {vessel: V, at: 0.7, diameter_mm: 1.6, angle_deg: 0}\n");
  const auto plain = generate_phantoms(t / "plain.yaml", 1).front();
  const auto nodule = generate_phantoms(t / "nodule.yaml", 1).front();
  size_t vessel_diff = 0, truth_diff = 0;
  for (size_t i = 0; i < plain.vessel.voxels(); ++i) {
    vessel_diff += plain.vessel[i] != nodule.vessel[i];
    truth_diff += plain.truth[i] != nodule.truth[i];
  }
  CHECK(vessel_diff == 0);
  CHECK(truth_diff == 0);
  REQUIRE(nodule.meta["calcium_nodules"].size() == 1);
  CHECK(plain.meta["calcium_nodules"].empty());
  // Its centre lies 1.5 + 0.3 x 1.6 mm from the centreline, and is calcium there.
  const auto& c = nodule.meta["calcium_nodules"][0]["centre_mm"];
  const double off = std::hypot(c[0].get<double>() - 8, c[1].get<double>() - 8);
  CHECK(off == Approx(1.5 + 0.48).margin(0.01));
  const auto idx = nodule.image.geometry().to_index({c[0].get<double>(), c[1].get<double>(), c[2].get<double>()});
  const int64_t x = std::llround(idx[0]), y = std::llround(idx[1]), z = std::llround(idx[2]);
  CHECK(nodule.image(x, y, z) == Approx(750));  // plaque.calcium_hu, no PSF here
  CHECK(plain.image(x, y, z) < 100);
}

TEST_CASE("a side branch opens from its parent's lumen towards its own side only", "[phantoms][spec]") {
  // A trunk along x (radius 1.6 mm) narrowed by 60 % (lumen radius 0.64 mm) where a
  // 1.2 mm branch leaves its axis at 60 degrees towards +y. The branch's tube ends flat
  // at its origin: beyond the trunk's narrowed lumen, on the side away from the branch,
  // is the trunk's plaque (a rounded cap would paint it lumen out to 1.2 mm), and
  // towards the branch its lumen opens through the plaque.
  test::TempDir t;
  test::write_file(t / "fork.yaml", R"(name: fork
size: [80, 60, 40]
spacing: [0.3, 0.3, 0.3]
vessels:
  - name: trunk
    centreline: {type: straight, from: [0, 6, 6], to: [23.7, 6, 6]}
    radius_mm: 1.6
  - name: branch
    parent: trunk
    parent_at: 0.5
    centreline: {type: straight, to: [17.85, 16.26, 6]}
    radius_mm: 1.2
stenoses:
  - {vessel: trunk, at: 0.5, obstruction: 0.6, length_mm: 6, profile: flat}
)");
  const auto d = generate_phantoms(t / "fork.yaml", 1).front();
  const Eigen::Vector3d junction(11.85, 6, 6);
  CHECK(test::mask_at(d.vessel, junction));
  for (double r : {0.9, 1.1}) {
    CAPTURE(r);
    CHECK_FALSE(test::mask_at(d.vessel, junction + Eigen::Vector3d(0, -r, 0)));  // away from the branch
    CHECK(test::mask_at(d.vessel, junction + Eigen::Vector3d(0.5 * r, 0.866 * r, 0)));  // into it
  }
  // The trunk's plaque is where the cap was: the stenosis keeps its narrowing there.
  CHECK(d.image(static_cast<int64_t>(std::lround(11.85 / 0.3)), static_cast<int64_t>(std::lround((6 - 1.0) / 0.3)), 20) < 200);
}
