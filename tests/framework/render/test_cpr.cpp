// Curved planar reformation and cross-sections (framework/render/cpr.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "framework/render/cpr.h"

using namespace stenomap;
using namespace stenomap::render;

namespace {

// Random-looking but smooth values, so that a misplaced sample shows.
Volume<float> test_volume() {
  Geometry g;
  g.size = {20, 21, 30};
  g.spacing = {0.5, 0.5, 0.5};
  g.origin = {-5, -5, 0};
  Volume<float> v(g);
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) v(x, y, z) = float(100 * std::sin(0.7 * x + 0.3 * y) + 40 * std::cos(0.45 * z) + 7 * x * y);
  return v;
}

uint8_t grey(float hu, const CprOptions& o) {
  return to_unorm8(std::clamp(float((hu - (o.level - o.window / 2)) / o.window), 0.0f, 1.0f));
}

}  // namespace

TEST_CASE("the straightened CPR of a straight vessel along z is its axial slices, line by line", "[cpr]") {
  const Volume<float> v = test_volume();
  const auto& g = v.geometry();
  // The path runs along z through x = 0.25 mm (between voxel columns 10 and 11) and the
  // centre of row y = 10, so the CPR's columns land on voxel centres.
  const double x0 = g.origin[0] + 10.5 * g.spacing[0], y0 = g.origin[1] + 10 * g.spacing[1];
  CprPath path({{x0, y0, 0}, {x0, y0, 14.5}}, {1, 0, 0});
  CprOptions o;
  o.pixel_mm = 0.5;
  o.half_width_mm = 4;  // 16 columns: voxels 3 .. 18
  o.window = 800;
  o.level = 100;
  const Image cpr = render_straightened_cpr(v, path, o);
  REQUIRE(cpr.width == 16);
  REQUIRE(cpr.height == 30);
  for (int i = 0; i < cpr.height; ++i)
    for (int j = 0; j < cpr.width; ++j) {
      CAPTURE(i, j);
      REQUIRE(cpr.pixel(j, i)[0] == grey(v(3 + j, 10, i), o));
    }
  // The cross-section at arc 5 mm is the axial slice z = 10, +b = t x n = +y at the top.
  const Image xs = render_cross_section(v, path, 5.0, o);
  REQUIRE(xs.width == 16);
  for (int i = 0; i < xs.height; ++i)
    for (int j = 0; j < xs.width; ++j) {
      CAPTURE(i, j);
      const double y = y0 + o.half_width_mm - (i + 0.5) * o.pixel_mm;  // between rows: the mean of two
      const double fy = (y - g.origin[1]) / g.spacing[1];
      const int y_lo = int(std::floor(fy));
      const float hu = float(v(3 + j, y_lo, 10) + (fy - y_lo) * (v(3 + j, y_lo + 1, 10) - v(3 + j, y_lo, 10)));
      REQUIRE(std::abs(int(xs.pixel(j, i)[0]) - int(grey(hu, o))) <= 1);
    }
}

TEST_CASE("the transported frame stays orthonormal and turns without flipping along a helix", "[cpr]") {
  std::vector<std::array<double, 3>> helix;
  for (int k = 0; k <= 400; ++k) {
    const double a = 0.02 * k;
    helix.push_back({10 * std::cos(a), 10 * std::sin(a), 2.0 * a});
  }
  const CprPath path(helix, {0, 0, 1});
  REQUIRE(path.length_mm() == Approx(8.0 * std::sqrt(100.0 + 4.0)).epsilon(1e-3));
  auto dot = [](const auto& a, const auto& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  CprPath::Frame prev = path.frame_at(0);
  for (double s = 0.25; s < path.length_mm(); s += 0.25) {
    const CprPath::Frame f = path.frame_at(s);
    CAPTURE(s);
    CHECK(std::abs(dot(f.t, f.n)) < 1e-6);
    CHECK(std::abs(dot(f.t, f.b)) < 1e-6);
    CHECK(dot(f.n, f.n) == Approx(1).epsilon(1e-9));
    CHECK(dot(f.n, prev.n) > 0.99);  // no flips between neighbouring rows
    prev = f;
  }
}

TEST_CASE("a CPR refuses a path of one point and a zero pixel", "[cpr][bad-input]") {
  CHECK_THROWS_WITH(CprPath({{0, 0, 0}}), Catch::Contains("at least 2 points"));
  const Volume<float> v = test_volume();
  CprOptions o;
  o.pixel_mm = 0;
  CHECK_THROWS_WITH(render_straightened_cpr(v, CprPath({{0, 0, 0}, {0, 0, 5}}), o), Catch::Contains("> 0 mm"));
}
