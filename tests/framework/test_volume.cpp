#include <catch2/catch.hpp>

#include "framework/volume/morphology.h"
#include "framework/volume/volume.h"

using namespace stenomap;

TEST_CASE("volume indexes x fastest and copies share voxels until cloned", "[volume]") {
  Geometry g;
  g.size = {4, 3, 2};
  Volume<float> v(g, 0.f);
  v(1, 2, 1) = 5.f;
  CHECK(v.index(1, 2, 1) == 1 + 4 * (2 + 3 * 1));
  CHECK(v[v.index(1, 2, 1)] == 5.f);
  Volume<float> shared = v;
  shared(0, 0, 0) = 7.f;
  CHECK(v(0, 0, 0) == 7.f);
  Volume<float> deep = v.clone();
  deep(0, 0, 0) = 1.f;
  CHECK(v(0, 0, 0) == 7.f);
}

TEST_CASE("physical and index coordinates are inverse under spacing, origin and direction", "[volume]") {
  Geometry g;
  g.size = {10, 10, 10};
  g.spacing = {0.35, 0.4, 0.45};
  g.origin = {-10, 5, 2};
  g.direction = {0, -1, 0, 1, 0, 0, 0, 0, 1};  // a 90 degree rotation about z
  auto p = g.to_physical({2, 3, 4});
  CHECK(p[0] == Approx(-10 - 0.4 * 3));
  CHECK(p[1] == Approx(5 + 0.35 * 2));
  CHECK(p[2] == Approx(2 + 0.45 * 4));
  auto i = g.to_index(p);
  CHECK(i[0] == Approx(2));
  CHECK(i[1] == Approx(3));
  CHECK(i[2] == Approx(4));
  // The nearest voxel rounds the continuous index and clamps it into the grid.
  CHECK(g.nearest_voxel(g.to_physical({2.4, 6.6, 3.5001})) == std::array<int64_t, 3>{2, 7, 4});
  CHECK(g.nearest_voxel(g.to_physical({-3, 12.2, 9.6})) == std::array<int64_t, 3>{0, 9, 9});
}

TEST_CASE("8-bit maps store [0,1] as 0..255 with rounding and clamping", "[volume]") {
  Geometry g;
  g.size = {5, 1, 1};
  Volume<float> m(g);
  m[0] = 0.f, m[1] = 1.f, m[2] = 0.5f, m[3] = 1.7f, m[4] = -0.2f;
  auto q = quantize_unit_interval(m);
  CHECK(q[0] == 0);
  CHECK(q[1] == 255);
  CHECK(q[2] == 128);
  CHECK(q[3] == 255);
  CHECK(q[4] == 0);
  auto back = dequantize_unit_interval(q);
  CHECK(back[2] == Approx(128.f / 255.f));
}

TEST_CASE("statistics count NaNs and exclude them from min, max, mean and std", "[volume]") {
  Geometry g;
  g.size = {4, 1, 1};
  Volume<float> v(g);
  v[0] = 1, v[1] = 3, v[2] = std::nanf(""), v[3] = 5;
  auto s = statistics(v);
  CHECK(s.nan_count == 1);
  CHECK(s.min == 1);
  CHECK(s.max == 5);
  CHECK(s.mean == Approx(3));
  CHECK(s.std == Approx(std::sqrt(8.0 / 3.0)));
  CHECK_THROWS(require_finite(v, "x"));
}

TEST_CASE("cube dilation equals the brute-force chessboard neighbourhood", "[volume][morphology]") {
  Geometry g;
  g.size = {13, 11, 9};
  Volume<uint8_t> m(g, 0);
  uint32_t state = 12345;
  for (auto& v : m) {
    state = state * 1664525u + 1013904223u;
    v = (state >> 24) < 6 ? 1 : 0;
  }
  for (int r : {1, 2}) {
    Volume<uint8_t> d = m.clone();
    dilate_cube(d, r);
    for (int64_t z = 0; z < m.nz(); ++z)
      for (int64_t y = 0; y < m.ny(); ++y)
        for (int64_t x = 0; x < m.nx(); ++x) {
          uint8_t want = 0;
          for (int64_t c = z - r; c <= z + r; ++c)
            for (int64_t b = y - r; b <= y + r; ++b)
              for (int64_t a = x - r; a <= x + r; ++a) want |= m.inside(a, b, c) && m(a, b, c);
          REQUIRE(d(x, y, z) == want);
        }
  }
}
