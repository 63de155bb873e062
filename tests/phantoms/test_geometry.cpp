// The lumen the masks describe matches the nominal geometry: the diameter at each
// stenosis centre is (1 - obstruction) x the reference diameter, within 10 % or one
// voxel, for straight, eccentric, anisotropic and coronary-tree vessels.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "phantoms/phantom.h"
#include "tests/phantoms/lumen_measure.h"

using namespace stenomap;

namespace {

// Checks every stenosis of the dataset; returns how many were measured.
int check_stenosis_diameters(const PhantomDataset& d) {
  const auto& sp = d.vessel.geometry().spacing;
  const double voxel = std::max({sp[0], sp[1], sp[2]});
  int checked = 0;
  for (const auto& st : d.meta["stenoses"]) {
    const double expected = st["lumen_diameter_mm"].get<double>(), reference = st["reference_diameter_mm"].get<double>();
    const double measured = test::lumen_diameter(d.vessel, test::vec(st["centre_mm"]), test::vec(st["direction"]), reference / 2 + 0.5);
    INFO(fmt::format("{} {} {}: {} % stenosis, expected {:.3f} mm, measured {:.3f} mm", d.name, st["vessel"].get<std::string>(),
                     st["segment_name"].get<std::string>(), st["obstruction_percent"].get<double>(), expected, measured));
    CHECK((std::abs(measured - expected) <= 0.1 * expected || std::abs(measured - expected) <= voxel));
    ++checked;
  }
  return checked;
}

}  // namespace

TEST_CASE("the lumen diameter at each stenosis centre is (1 - obstruction) x nominal within 10 % or one voxel", "[phantoms][geometry]") {
  SECTION("three_stenoses with its defaults (Figure 3.5)") {
    CHECK(check_stenosis_diameters(generate_phantoms("three_stenoses", 1).front()) == 3);
  }
  SECTION("other diameters, grades, spacing, profiles and an eccentric lumen") {
    auto d = generate_phantoms("three_stenoses", 1,
                               {"diameter_mm=4.5", "obstructions=0.3,0.6,0.8,1.0", "spacing_mm=0.3", "slice_mm=0.4",
                                "profile=flat", "eccentricity=0.8", "plaque=calcified"});
    CHECK(check_stenosis_diameters(d.front()) == 4);
  }
  SECTION("a small vessel at coarse spacing") {
    auto d = generate_phantoms("three_stenoses", 1, {"diameter_mm=2.5", "spacing_mm=0.42", "profile=gaussian"});
    CHECK(check_stenosis_diameters(d.front()) == 3);
  }
  SECTION("a suite dataset with an occlusion, at 0.36 mm spacing") {
    CHECK(check_stenosis_diameters(generate_phantoms("challenge18", 1, {"only=challenge18_03", "noise_scale=0"}).front()) == 2);
  }
  SECTION("the curved, tortuous vessels of the coronary tree") {
    CHECK(check_stenosis_diameters(generate_phantoms("coronary_tree", 3, {"noise_hu=0"}).front()) == 5);
  }
}

TEST_CASE("away from stenoses the lumen has the nominal tapering diameter", "[phantoms][geometry]") {
  const auto d = generate_phantoms("three_stenoses", 1, {"diameter_mm=3.0", "spacing_mm=0.33"}).front();
  for (const auto& st : d.meta["stenoses"]) {
    Eigen::Vector3d c = test::vec(st["centre_mm"]);
    c.z() = 3.0;  // far from the stenosis in the middle
    const double measured = test::lumen_diameter(d.vessel, c, test::vec(st["direction"]), 2.5);
    CHECK(measured == Approx(3.0).epsilon(0.05));
  }
}

TEST_CASE("blob_and_line: the line touches the sphere at gap 0 and is separated by background otherwise", "[phantoms][geometry]") {
  auto profile_minimum = [](const PhantomDataset& d) {
    // Along x through the sphere centre and the line, between the two.
    const auto& g = d.image.geometry();
    const int64_t y = g.size[1] / 2, z = (g.size[2] - 1) / 2;
    const double blob_d = 12, margin = 5;
    float lowest = 1e9f;
    for (int64_t x = 0; x < g.size[0]; ++x) {
      const double px = g.origin[0] + x * g.spacing[0];
      if (px > margin + blob_d - 1 && px < margin + blob_d + 1.5) lowest = std::min(lowest, d.image(x, y, z));
    }
    return lowest;
  };
  const auto touching = generate_phantoms("blob_and_line", 1).front();
  const auto apart = generate_phantoms("blob_and_line", 1, {"gap_mm=2"}).front();
  CHECK(profile_minimum(touching) > 200);  // no background between them
  CHECK(profile_minimum(apart) < 20);      // background (0 HU) between them
  CHECK(touching.meta["stenoses"].empty());
}
