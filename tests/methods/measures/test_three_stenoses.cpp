// Figure 3.5 (§3.3.3) on three_stenoses: the stenosis map peaks at each constriction in
// the order of the obstruction (50 < 70 < 90 %) and is 0 on the normal tube.
#include <catch2/catch.hpp>

#include <iostream>

#include "phantoms/phantom.h"
#include "tests/methods/measures/measure_test_support.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

// The geometry three_stenoses builds (three_stenoses.cpp): tubes along z at
// x = (i + 1/2) pitch, centred in y, each stenosis in the middle of its tube. 40 mm
// tubes so that the normal parts beyond two stenosis lengths are 8 mm long.
struct ThreeStenoses {
  double diameter = 3.5, stenosis_length = 6, pitch = std::max(3 * diameter, diameter + 6);
  PhantomDataset d = generate_phantoms("three_stenoses", 1, {"noise_hu=0", "length_mm=40"}).front();
  double cy = 0.5 * (d.image.ny() - 1) * d.image.geometry().spacing[1],
         cz = 0.5 * (d.image.nz() - 1) * d.image.geometry().spacing[2];

  // Within the tube's wall (+1 mm) of tube i.
  bool near_tube(const std::array<double, 3>& p, int i) const {
    return std::hypot(p[0] - (i + 0.5) * pitch, p[1] - cy) <= diameter / 2 + 1.0;
  }
  bool at_stenosis(const std::array<double, 3>& p, int i) const {
    return near_tube(p, i) && std::abs(p[2] - cz) <= stenosis_length;
  }
  bool normal_part(const std::array<double, 3>& p, int i) const {
    return near_tube(p, i) && std::abs(p[2] - cz) > 2 * stenosis_length;
  }
};

const ThreeStenoses& three_stenoses() {
  static const ThreeStenoses s;
  return s;
}

struct Peaks {
  float at[3], normal[3];
};

Peaks peaks(const ThreeStenoses& s, const Volume<float>& map) {
  Peaks k{};
  for (int i = 0; i < 3; ++i) {
    k.at[i] = max_of(values_where(map, [&](auto& p) { return s.at_stenosis(p, i); }));
    k.normal[i] = max_of(values_where(map, [&](auto& p) { return s.normal_part(p, i); }));
  }
  return k;
}

void print(const char* name, const Peaks& k) {
  std::cout << "[figure 3.5] " << name << " peaks at 50/70/90 %: " << k.at[0] << " " << k.at[1] << " " << k.at[2]
            << "; maxima on the normal parts: " << k.normal[0] << " " << k.normal[1] << " " << k.normal[2] << "\n";
}

}  // namespace

TEST_CASE("the stenosis map peaks at each constriction in the order 50 < 70 < 90 % and is 0 on the normal tube (Figure 3.5)",
          "[measures][stenosis_map][figure3.5]") {
  const ThreeStenoses& s = three_stenoses();
  const Peaks k = peaks(s, run_measure("stenosis_map", {}, s.d.image));
  print("stenosis_map", k);
  CHECK(k.at[0] > 0.f);
  CHECK(k.at[0] < k.at[1]);
  CHECK(k.at[1] < k.at[2]);
  // Off the stenoses l1 is 0 up to rounding, and F_N(l1/|l3| = 0) = exp(-1/(2 beta^2)) =
  // 4.5e-7 at beta = 0.185: zero for any threshold, and far below the 50 % peak.
  for (int i = 0; i < 3; ++i) {
    CHECK(k.normal[i] < 1e-5f);
    CHECK(k.normal[i] < 0.01f * k.at[0]);
  }
}

// A documented finding: the literal method misses every stenosis. Its line mask needs
// l1 < 0 (and G_lambda1 < T_G), but at a constriction l1 > 0, and with no dilation of
// the line mask the constriction pass never looks there.
TEST_CASE("the stenosis map as published detects none of the three stenoses", "[measures][stenosis_map][figure3.5][published]") {
  const ThreeStenoses& s = three_stenoses();
  const Peaks k = peaks(s, run_measure("stenosis_map_published", {}, s.d.image));
  print("stenosis_map_published", k);
  for (int i = 0; i < 3; ++i) CHECK(k.at[i] == 0.f);
}
