// Region scoring, eq. (3.15), on hand-built volumes with known answers.
#include <catch2/catch.hpp>
#include <oneapi/tbb/global_control.h>

#include <cmath>
#include <limits>
#include <random>

#include "eval/region_score.h"
#include "framework/util/error.h"
#include "tests/eval/hand_built.h"

using namespace stenomap;
using namespace stenomap::eval;
using test::fill_box;

namespace {

RegionScoreOptions with(double threshold = 0.5, Connectivity c = Connectivity::Vertex, int64_t min_size = 1,
                        double tolerance_mm = 0) {
  return {{threshold, c, min_size}, tolerance_mm, TruthRegionMode::Labels};
}

struct Scene {
  Volume<float> map;
  Volume<uint8_t> truth;
  explicit Scene(Geometry g) : map(g, 0.f), truth(g, 0) {}
};

}  // namespace

TEST_CASE("a detection overlapping a truth region detects it, with no error of either kind", "[eval][regions]") {
  Scene s(test::grid(20, 20, 20));
  fill_box<uint8_t>(s.truth, {5, 5, 5}, {8, 8, 8}, 1);
  fill_box(s.map, {7, 7, 7}, {10, 10, 10}, 0.9f);
  RegionScore r = score_regions(s.map, s.truth, with());
  CHECK(r.e_fp == 0);
  CHECK(r.e_fn == 0);
  REQUIRE(r.detected.size() == 1);
  CHECK(r.detected[0].matched_labels == std::vector<int>{1});
  REQUIRE(r.truth.size() == 1);
  CHECK(r.truth[0].detected_by == std::vector<int>{1});
}

TEST_CASE("a detection far from every truth region is one false positive", "[eval][regions]") {
  Scene s(test::grid(30, 20, 20));
  fill_box<uint8_t>(s.truth, {2, 2, 2}, {4, 4, 4}, 1);
  fill_box(s.map, {2, 2, 2}, {4, 4, 4}, 0.8f);
  fill_box(s.map, {20, 10, 10}, {23, 12, 12}, 0.7f);
  RegionScore r = score_regions(s.map, s.truth, with());
  CHECK(r.e_fp == 1);
  CHECK(r.e_fn == 0);
  REQUIRE(r.detected.size() == 2);
  CHECK_FALSE(r.detected[0].false_positive());
  CHECK(r.detected[1].false_positive());
}

TEST_CASE("a truth region no detection touches is one false negative", "[eval][regions]") {
  Scene s(test::grid(30, 20, 20));
  fill_box<uint8_t>(s.truth, {2, 2, 2}, {4, 4, 4}, 1);
  fill_box<uint8_t>(s.truth, {20, 10, 10}, {22, 12, 12}, 2);
  fill_box(s.map, {3, 3, 3}, {5, 5, 5}, 0.8f);
  RegionScore r = score_regions(s.map, s.truth, with());
  CHECK(r.e_fp == 0);
  CHECK(r.e_fn == 1);
  REQUIRE(r.truth.size() == 2);
  CHECK(r.truth[0].detected());
  CHECK_FALSE(r.truth[1].detected());
  CHECK(r.truth[1].region.label == 2);
}

TEST_CASE("one truth region split into two detections is one true positive and no false positive", "[eval][regions]") {
  Scene s(test::grid(30, 10, 10));
  fill_box<uint8_t>(s.truth, {2, 3, 3}, {20, 5, 5}, 1);
  fill_box(s.map, {2, 3, 3}, {8, 5, 5}, 0.9f);
  fill_box(s.map, {12, 3, 3}, {20, 5, 5}, 0.9f);
  RegionScore r = score_regions(s.map, s.truth, with());
  CHECK(r.detected.size() == 2);
  CHECK(r.e_fp == 0);
  CHECK(r.e_fn == 0);
  CHECK(r.truth_detected() == 1);
  CHECK(r.truth[0].detected_by == std::vector<int>{1, 2});
}

TEST_CASE("two truth regions merged by one detection are both detected, with no false positive", "[eval][regions]") {
  Scene s(test::grid(30, 10, 10));
  fill_box<uint8_t>(s.truth, {2, 3, 3}, {5, 5, 5}, 1);
  fill_box<uint8_t>(s.truth, {15, 3, 3}, {18, 5, 5}, 2);
  fill_box(s.map, {3, 4, 4}, {16, 4, 4}, 0.9f);
  RegionScore r = score_regions(s.map, s.truth, with());
  REQUIRE(r.detected.size() == 1);
  CHECK(r.detected[0].matched_labels == std::vector<int>{1, 2});
  CHECK(r.e_fp == 0);
  CHECK(r.e_fn == 0);
  CHECK(r.truth_detected() == 2);
}

TEST_CASE("diagonally touching voxels are one region at 26 connectivity and two at 6", "[eval][regions]") {
  Scene s(test::grid(12, 12, 12));
  s.truth(5, 5, 5) = 1;
  s.map(5, 5, 5) = 0.9f;
  s.map(6, 6, 6) = 0.9f;  // shares only a corner with (5, 5, 5)
  RegionScore r26 = score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex));
  CHECK(r26.detected.size() == 1);
  CHECK(r26.e_fp == 0);
  RegionScore r6 = score_regions(s.map, s.truth, with(0.5, Connectivity::Face));
  CHECK(r6.detected.size() == 2);
  CHECK(r6.e_fp == 1);
  CHECK(r6.e_fn == 0);
}

TEST_CASE("min_size drops specks: neither false positives nor detections", "[eval][regions]") {
  Scene s(test::grid(30, 20, 20));
  fill_box<uint8_t>(s.truth, {2, 2, 2}, {4, 4, 4}, 1);
  fill_box<uint8_t>(s.truth, {10, 10, 10}, {12, 12, 12}, 2);
  fill_box(s.map, {2, 2, 2}, {4, 4, 4}, 0.8f);    // 27 voxels on truth 1
  fill_box(s.map, {11, 11, 11}, {11, 11, 12}, 0.8f);  // a 2-voxel speck on truth 2
  fill_box(s.map, {25, 15, 15}, {26, 15, 15}, 0.8f);  // a 2-voxel speck far away
  RegionScore keep = score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex, 1));
  CHECK(keep.e_fp == 1);
  CHECK(keep.e_fn == 0);
  RegionScore drop = score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex, 3));
  CHECK(drop.detected.size() == 1);
  CHECK(drop.dropped_small == 2);
  CHECK(drop.e_fp == 0);
  CHECK(drop.e_fn == 1);  // truth 2 was found only by a speck
}

TEST_CASE("the tolerance is a physical distance: anisotropic spacing is honoured", "[eval][regions]") {
  Scene s(test::grid(30, 20, 12, {0.5, 0.5, 2.0}));
  s.truth(10, 10, 5) = 1;
  SECTION("one slice away in z is 2 mm") {
    s.map(10, 10, 6) = 0.9f;
    CHECK(score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex, 1, 1.9)).e_fp == 1);
    RegionScore r = score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex, 1, 2.0));
    CHECK(r.e_fp == 0);
    CHECK(r.e_fn == 0);
  }
  SECTION("three voxels away in x is 1.5 mm") {
    s.map(13, 10, 5) = 0.9f;
    CHECK(score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex, 1, 1.4)).e_fn == 1);
    CHECK(score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex, 1, 1.5)).e_fn == 0);
  }
  SECTION("two voxels in x and one slice in z is sqrt(1 + 4) mm") {
    s.map(12, 10, 6) = 0.9f;
    CHECK(score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex, 1, 2.23)).e_fp == 1);
    CHECK(score_regions(s.map, s.truth, with(0.5, Connectivity::Vertex, 1, 2.24)).e_fp == 0);
  }
}

TEST_CASE("with a tolerance, touching equals a brute-force minimum distance between voxel centres", "[eval][regions]") {
  const Geometry g = test::grid(16, 14, 9, {0.6, 0.8, 1.7});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    Scene s(g);
    fill_box<uint8_t>(s.truth, {4, 4, 3}, {7, 6, 4}, 1);  // a box and a random scatter, label 2
    for (size_t i = 0; i < s.truth.voxels(); ++i)
      if (u(rng) < 0.01) s.truth[i] = 2;
    for (size_t i = 0; i < s.map.voxels(); ++i) s.map[i] = u(rng) < 0.04 ? 0.9f : 0.f;
    const double tol = 0.5 + trial * 0.4;
    RegionScore r = score_regions(s.map, s.truth, with(0.5, Connectivity::Face, 1, tol));
    Detection d = detect_regions(s.map, {0.5, Connectivity::Face, 1});
    for (size_t k = 0; k < r.truth.size(); ++k) {
      std::vector<int> expected;
      for (const DetectedRegion& det : d.regions) {
        double best = std::numeric_limits<double>::infinity();
        for (int64_t z = 0; z < g.size[2]; ++z)
          for (int64_t y = 0; y < g.size[1]; ++y)
            for (int64_t x = 0; x < g.size[0]; ++x) {
              if (d.region_at(x, y, z) != det.id - 1) continue;
              for (int64_t c = 0; c < static_cast<int64_t>(s.truth.voxels()); ++c) {
                if (s.truth[static_cast<size_t>(c)] != r.truth[k].region.label) continue;
                const int64_t cx = c % g.size[0], cy = (c / g.size[0]) % g.size[1], cz = c / (g.size[0] * g.size[1]);
                best = std::min(best, std::hypot((x - cx) * 0.6, (y - cy) * 0.8, (z - cz) * 1.7));
              }
            }
        if (best <= tol + 1e-9) expected.push_back(det.id);
      }
      INFO("trial " << trial << " tolerance " << tol << " truth label " << r.truth[k].region.label);
      CHECK(r.truth[k].detected_by == expected);
    }
  }
}

TEST_CASE("detection is map > threshold, strictly", "[eval][regions]") {
  Scene s(test::grid(10, 10, 10));
  s.truth(2, 2, 2) = 1;
  s.map(2, 2, 2) = 0.5f;
  CHECK(score_regions(s.map, s.truth, with(0.5)).e_fn == 1);
  s.map(2, 2, 2) = std::nextafter(0.5f, 1.f);
  CHECK(score_regions(s.map, s.truth, with(0.5)).e_fn == 0);
  s.map(2, 2, 2) = std::numeric_limits<float>::quiet_NaN();
  CHECK(score_regions(s.map, s.truth, with(0.0)).e_fn == 1);
}

TEST_CASE("a detected region reports its size, peak, peak voxel and centre in voxels and mm", "[eval][regions]") {
  Geometry g = test::grid(10, 10, 10, {0.5, 0.5, 2.0});
  g.origin = {10, 20, 30};
  Scene s(g);
  fill_box(s.map, {2, 4, 6}, {3, 5, 7}, 0.6f);  // 8 voxels, centre (2.5, 4.5, 6.5)
  s.map(3, 4, 7) = 0.95f;
  s.map(3, 5, 7) = 0.95f;  // a tie: the first in raster order is the peak voxel
  RegionScore r = score_regions(s.map, s.truth, with());
  REQUIRE(r.detected.size() == 1);
  const DetectedRegion& d = r.detected[0].region;
  CHECK(d.size == 8);
  CHECK(d.peak == Approx(0.95f));
  CHECK(d.peak_voxel == std::array<int64_t, 3>{3, 4, 7});
  CHECK(d.centre_voxel[0] == Approx(2.5));
  CHECK(d.centre_voxel[1] == Approx(4.5));
  CHECK(d.centre_voxel[2] == Approx(6.5));
  CHECK(d.centre_mm[0] == Approx(10 + 1.25));
  CHECK(d.centre_mm[1] == Approx(20 + 2.25));
  CHECK(d.centre_mm[2] == Approx(30 + 13.0));
}

TEST_CASE("a binary truth with two blobs is one region by label and two by components", "[eval][regions]") {
  Scene s(test::grid(20, 10, 10));
  fill_box<uint8_t>(s.truth, {1, 1, 1}, {3, 3, 3}, 1);
  fill_box<uint8_t>(s.truth, {12, 1, 1}, {14, 3, 3}, 1);
  fill_box(s.map, {1, 1, 1}, {3, 3, 3}, 0.9f);
  RegionScoreOptions o = with();
  RegionScore by_label = score_regions(s.map, s.truth, o);
  CHECK(by_label.truth.size() == 1);
  CHECK(by_label.e_fn == 0);
  o.truth_regions = TruthRegionMode::Components;
  RegionScore by_component = score_regions(s.map, s.truth, o);
  REQUIRE(by_component.truth.size() == 2);
  CHECK(by_component.truth[1].region.size == 27);
  CHECK(by_component.e_fn == 1);
}

TEST_CASE("the region score JSON holds threshold, E_FP, E_FN and one entry per region", "[eval][regions]") {
  Scene s(test::grid(30, 10, 10));
  fill_box<uint8_t>(s.truth, {2, 2, 2}, {4, 4, 4}, 3);
  fill_box(s.map, {20, 2, 2}, {22, 4, 4}, 0.7f);
  nlohmann::json j = score_regions(s.map, s.truth, with(0.4)).to_json();
  CHECK(j["threshold"] == 0.4);
  CHECK(j["E_FP"] == 1);
  CHECK(j["E_FN"] == 1);
  REQUIRE(j["detected_regions"].size() == 1);
  CHECK(j["detected_regions"][0]["size"] == 27);
  CHECK(j["detected_regions"][0]["false_positive"] == true);
  REQUIRE(j["truth_regions"].size() == 1);
  CHECK(j["truth_regions"][0]["label"] == 3);
  CHECK(j["truth_regions"][0]["detected"] == false);
  CHECK(j["truth_regions"][0]["centre_voxel"] == nlohmann::json::array({3.0, 3.0, 3.0}));
}

TEST_CASE("a truth on another grid than the map is refused", "[eval][regions]") {
  Volume<float> map(test::grid(10, 10, 10), 0.f);
  Volume<uint8_t> truth(test::grid(10, 10, 11), 0);
  CHECK_THROWS_AS(score_regions(map, truth, with()), Error);
}

TEST_CASE("region scores are the same with one thread and with several", "[eval][regions]") {
  const Geometry g = test::grid(30, 28, 40, {0.4, 0.4, 0.6});
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  Scene s(g);
  for (auto& v : s.map) v = u(rng) * u(rng) * u(rng);
  for (uint8_t label = 1; label <= 5; ++label) fill_box<uint8_t>(s.truth, {4 * label, 5, 6 * label}, {4 * label + 2, 9, 6 * label + 3}, label);
  auto score = [&](size_t threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return score_regions(s.map, s.truth, with(0.2, Connectivity::Edge, 2, 0.8)).to_json();
  };
  const nlohmann::json one = score(1);
  CHECK(one["detected_count"].get<int>() > 10);
  CHECK(score(4) == one);
}
