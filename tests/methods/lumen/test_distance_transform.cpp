// The exact Euclidean distance transform against brute force, with anisotropic spacing.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "framework/volume/distance_transform.h"

using namespace stenomap;

TEST_CASE("distance to the background equals the brute-force nearest off voxel, spacing honoured", "[lumen][edt]") {
  Geometry g;
  g.size = {11, 9, 7};
  g.spacing = {0.4, 0.5, 0.9};
  Volume<uint8_t> mask(g, 1);
  std::mt19937 rng(3);
  std::vector<std::array<int64_t, 3>> off;
  for (int k = 0; k < 12; ++k) {
    std::array<int64_t, 3> p{int64_t(rng() % 11), int64_t(rng() % 9), int64_t(rng() % 7)};
    mask(p[0], p[1], p[2]) = 0;
    off.push_back(p);
  }
  const Volume<float> d = distance_to_background_mm(mask);
  const Volume<float> to = distance_to_mask_mm(mask);
  for (int64_t z = 0; z < 7; ++z)
    for (int64_t y = 0; y < 9; ++y)
      for (int64_t x = 0; x < 11; ++x) {
        double best = 1e30;
        for (const auto& p : off)
          best = std::min(best, std::hypot((x - p[0]) * 0.4, (y - p[1]) * 0.5, (z - p[2]) * 0.9));
        if (!mask(x, y, z)) {
          CHECK(d(x, y, z) == 0.f);
        } else {
          CHECK(d(x, y, z) == Approx(best).epsilon(1e-5));
        }
        if (mask(x, y, z)) CHECK(to(x, y, z) == 0.f);
        else CHECK((to(x, y, z) >= 0.4f - 1e-6f && to(x, y, z) <= 0.9f + 1e-6f));  // a neighbour is on
      }
}

TEST_CASE("a mask that is on everywhere is infinitely deep; the distance to an empty mask is infinite", "[lumen][edt]") {
  Geometry g;
  g.size = {4, 4, 4};
  const Volume<float> d = distance_to_background_mm(Volume<uint8_t>(g, 1));
  CHECK(std::isinf(d(2, 2, 2)));
  const Volume<float> e = distance_to_mask_mm(Volume<uint8_t>(g, 0));
  CHECK(std::isinf(e(1, 1, 1)));
}

TEST_CASE("a sparse mask (whole lines and planes of background) against brute force, both directions", "[lumen][edt]") {
  // The passes skip lines that are all sites; the first pass sweeps binary lines. Two
  // balls in a box wider than they are, so most x, y and z lines hold no mask voxel.
  Geometry g;
  g.size = {23, 17, 13};
  g.spacing = {0.35, 0.35, 0.45};
  Volume<uint8_t> mask(g, 0);
  std::vector<std::array<int64_t, 3>> on, off;
  for (int64_t z = 0; z < 13; ++z)
    for (int64_t y = 0; y < 17; ++y)
      for (int64_t x = 0; x < 23; ++x) {
        const bool in = std::hypot(x - 6, y - 8, z - 6) < 4 || std::hypot(x - 17.5, y - 5, (z - 7) * 1.3) < 2.5;
        mask(x, y, z) = in;
        (in ? on : off).push_back({x, y, z});
      }
  const Volume<float> depth = distance_to_background_mm(mask), to = distance_to_mask_mm(mask);
  auto nearest = [&](const std::vector<std::array<int64_t, 3>>& set, int64_t x, int64_t y, int64_t z) {
    double best = 1e30;
    for (const auto& p : set) best = std::min(best, std::hypot((x - p[0]) * 0.35, (y - p[1]) * 0.35, (z - p[2]) * 0.45));
    return best;
  };
  for (int64_t z = 0; z < 13; ++z)
    for (int64_t y = 0; y < 17; ++y)
      for (int64_t x = 0; x < 23; ++x) {
        if (mask(x, y, z)) {
          CHECK(depth(x, y, z) == Approx(nearest(off, x, y, z)).epsilon(1e-6));
          CHECK(to(x, y, z) == 0.f);
        } else {
          CHECK(depth(x, y, z) == 0.f);
          CHECK(to(x, y, z) == Approx(nearest(on, x, y, z)).epsilon(1e-6));
        }
      }
}
