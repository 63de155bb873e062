#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>

#include "methods/texture/adaptive_growing.h"

using namespace stenomap;
using namespace stenomap::texture;

namespace {

// Two materials split at x = nx/2: 100 on the left, 100 + contrast on the right, plus noise.
Volume<float> two_materials(int n, float contrast, double sigma, uint32_t seed) {
  Geometry g;
  g.size = {n, n, n};
  Volume<float> v(g);
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, float(sigma));
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) v(x, y, z) = (x < n / 2 ? 100.0f : 100.0f + contrast) + (sigma > 0 ? noise(rng) : 0.0f);
  return v;
}

// Voxel indices of the plane x = px, away from the other faces by `margin`.
std::vector<size_t> plane(const Volume<float>& v, int px, int margin) {
  std::vector<size_t> out;
  for (int z = margin; z < v.nz() - margin; ++z)
    for (int y = margin; y < v.ny() - margin; ++y) out.push_back(v.index(px, y, z));
  return out;
}

size_t plane_size(int n, int margin) { return size_t(n - 2 * margin) * (n - 2 * margin); }

double mean_radius(const LocalStatistics& s) {
  return std::accumulate(s.radius.begin(), s.radius.end(), 0.0) / double(s.radius.size());
}

}  // namespace

TEST_CASE("hulls partition the ball: their sizes add up to the voxels within radius r", "[growing]") {
  size_t total = 0;
  for (int r = 0; r <= 6; ++r) total += hull_offsets(r).size();
  size_t ball = 0;
  for (int z = -6; z <= 6; ++z)
    for (int y = -6; y <= 6; ++y)
      for (int x = -6; x <= 6; ++x) ball += x * x + y * y + z * z <= 36;
  REQUIRE(total == ball);
  REQUIRE(hull_offsets(1).size() == 6);
}

TEST_CASE("on a noise-free two-material volume the radius is small beside the boundary and r_max inside", "[growing]") {
  Volume<float> v = two_materials(32, 60.0f, 0.0, 1);
  GrowingOptions o;
  // The last voxel of the left material: its r = 1 sphere already holds one voxel of the
  // right one, so the r = 2 hull (9 of 26 voxels on the right) still passes both tests;
  // r = 3 does not.
  LocalStatistics beside = adaptive_growing(v, plane(v, 15, 7), o);
  LocalStatistics deep = adaptive_growing(v, plane(v, 6, 7), o);  // 10 voxels from the boundary
  for (auto r : beside.radius) REQUIRE(r == 2);
  for (auto r : deep.radius) REQUIRE(r == 6);
  for (size_t i = 0; i < deep.mean.size(); ++i) {
    REQUIRE(deep.mean[i] == Approx(100.0f));
    REQUIRE(deep.std[i] == Approx(0.0f).margin(1e-4));
  }
}

TEST_CASE("the sphere's mean and standard deviation estimate the material under noise", "[growing]") {
  Volume<float> v = two_materials(32, 60.0f, 4.0, 7);
  LocalStatistics deep = adaptive_growing(v, plane(v, 6, 7), GrowingOptions{});
  double mean = std::accumulate(deep.mean.begin(), deep.mean.end(), 0.0) / deep.mean.size();
  double sd = std::accumulate(deep.std.begin(), deep.std.end(), 0.0) / deep.std.size();
  REQUIRE(mean == Approx(100.0).margin(0.3));
  REQUIRE(sd == Approx(4.0).epsilon(0.1));
}

// Figure 4.3: the radius distribution for Gaussian noise of sigma = 2, 4, 6 on a step of
// 10. Both tests are scale invariant, so deep inside a material the distribution is the
// same for every sigma (the same noise pattern, scaled), and about (1 - alpha)^2 of the
// spheres pass each of the 5 growing steps; beside the step more noise hides it and the
// spheres grow further.
TEST_CASE("radius distribution under noise of sigma 2, 4, 6 (Figure 4.3)", "[growing]") {
  std::vector<double> beside_means;
  std::vector<std::array<int, 7>> deep_histograms;
  GrowingOptions o;
  for (double sigma : {2.0, 4.0, 6.0}) {
    Volume<float> v = two_materials(32, 10.0f, sigma, 11);
    LocalStatistics beside = adaptive_growing(v, plane(v, 15, 7), o);
    LocalStatistics deep = adaptive_growing(v, plane(v, 6, 7), o);
    std::array<int, 7> histogram{};
    for (auto r : deep.radius) ++histogram[r];
    std::cout << "sigma " << sigma << ": deep radius histogram r=1..6:";
    for (int r = 1; r <= 6; ++r) std::cout << " " << histogram[r];
    std::cout << "; mean radius beside the step " << mean_radius(beside) << ", deep " << mean_radius(deep) << "\n";
    beside_means.push_back(mean_radius(beside));
    deep_histograms.push_back(histogram);
  }
  REQUIRE(beside_means[0] < beside_means[1]);
  REQUIRE(beside_means[1] < beside_means[2]);
  REQUIRE(deep_histograms[1] == deep_histograms[0]);
  REQUIRE(deep_histograms[2] == deep_histograms[0]);
  double reach_r_max = deep_histograms[0][6] / double(plane_size(32, 7));
  REQUIRE(reach_r_max == Approx(std::pow(1 - o.alpha_normality, 5) * std::pow(1 - o.alpha_similarity, 5)).margin(0.1));
}
