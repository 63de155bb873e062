// FROC points and area on hand-computed cases, and the monotonicity of sensitivity.
#include <catch2/catch.hpp>

#include <random>

#include "eval/froc.h"
#include "tests/eval/hand_built.h"

using namespace stenomap;
using namespace stenomap::eval;
using test::fill_box;

namespace {

FrocPoint point(double fp, double sensitivity) {
  FrocPoint p;
  p.fp_per_dataset = fp;
  p.sensitivity = sensitivity;
  return p;
}

}  // namespace

TEST_CASE("the FROC area integrates the best sensitivity reached at each FP rate, over the FP limit", "[eval][froc]") {
  // S = 0.5 on [0, 1), 0.75 on [1, 3), 1 on [3, 4]: (0.5 + 1.5 + 1) / 4.
  CHECK(froc_area({point(0, 0.5), point(1, 0.75), point(3, 1.0)}, 4).value() == Approx(0.75));
  // Order does not matter; a worse point at a higher FP rate does not lower the curve;
  // points beyond the limit do not count.
  CHECK(froc_area({point(3, 1.0), point(2, 0.6), point(0, 0.5), point(1, 0.75), point(9, 0.2)}, 4).value() ==
        Approx(0.75));
  // Below the first operating point nothing is reached.
  CHECK(froc_area({point(2, 1.0)}, 4).value() == Approx(0.5));
  CHECK(froc_area({point(0, 1.0)}, 4).value() == Approx(1.0));
  CHECK_FALSE(froc_area({}, 4).has_value());
}

TEST_CASE("FROC points over two datasets pool truth regions and average false positives", "[eval][froc]") {
  const Geometry g = test::grid(40, 10, 10);
  // Dataset A: truth regions peaking at 0.8 and 0.4, a false positive at 0.6.
  Volume<float> map_a(g, 0.f);
  Volume<uint8_t> truth_a(g, 0);
  fill_box<uint8_t>(truth_a, {2, 2, 2}, {4, 4, 4}, 1);
  fill_box<uint8_t>(truth_a, {12, 2, 2}, {14, 4, 4}, 2);
  fill_box(map_a, {2, 2, 2}, {4, 4, 4}, 0.8f);
  fill_box(map_a, {12, 2, 2}, {14, 4, 4}, 0.4f);
  fill_box(map_a, {30, 5, 5}, {31, 6, 6}, 0.6f);
  // Dataset B: one truth region at 0.3, a false positive at 0.9.
  Volume<float> map_b(g, 0.f);
  Volume<uint8_t> truth_b(g, 0);
  fill_box<uint8_t>(truth_b, {5, 5, 5}, {6, 6, 6}, 1);
  fill_box(map_b, {5, 5, 5}, {6, 6, 6}, 0.3f);
  fill_box(map_b, {30, 2, 2}, {31, 3, 3}, 0.9f);
  RegionTruth ta(truth_a, 0), tb(truth_b, 0);

  Froc f = compute_froc({{&map_a, &ta}, {&map_b, &tb}}, {0.2, 0.5, 0.7, 0.95}, {}, 2.0);
  REQUIRE(f.points.size() == 4);
  CHECK(f.points[0].fp_per_dataset == 1.0);  // T 0.2: both FPs, all 3 truths
  CHECK(*f.points[0].sensitivity == 1.0);
  CHECK(f.points[1].fp_per_dataset == 1.0);  // T 0.5: both FPs, 1 truth
  CHECK(*f.points[1].sensitivity == Approx(1.0 / 3));
  CHECK(f.points[2].fp_per_dataset == 0.5);  // T 0.7: B's FP, 1 truth
  CHECK(*f.points[2].sensitivity == Approx(1.0 / 3));
  CHECK(f.points[3].fp_per_dataset == 0.0);  // T 0.95: nothing
  CHECK(*f.points[3].sensitivity == 0.0);
  CHECK(f.points[0].truth_total == 3);
  // S = 0 on [0, 0.5), 1/3 on [0.5, 1), 1 on [1, 2].
  CHECK(f.area.value() == Approx((0.5 / 3 + 1.0) / 2));
}

TEST_CASE("sensitivity never rises with the threshold", "[eval][froc]") {
  const Geometry g = test::grid(24, 20, 16, {0.7, 0.7, 1.2});
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0, 1);
  for (int trial = 0; trial < 4; ++trial) {
    Volume<float> map(g, 0.f);
    for (auto& v : map) v = u(rng) * u(rng);
    Volume<uint8_t> truth(g, 0);
    for (uint8_t label = 1; label <= 6; ++label) {
      const int64_t x = static_cast<int64_t>(u(rng) * 20), y = static_cast<int64_t>(u(rng) * 16),
                    z = static_cast<int64_t>(u(rng) * 12);
      fill_box<uint8_t>(truth, {x, y, z}, {x + 3, y + 3, z + 3}, label);
    }
    RegionTruth t(truth, 0.7 * trial);
    std::vector<double> thresholds;
    for (int i = 0; i <= 40; ++i) thresholds.push_back(i / 40.0);
    Froc f = compute_froc({{&map, &t}}, thresholds, {0.5, Connectivity::Vertex, 1 + trial}, 5.0);
    for (size_t i = 1; i < f.points.size(); ++i) {
      INFO("trial " << trial << " threshold " << f.points[i].threshold);
      CHECK(*f.points[i].sensitivity <= *f.points[i - 1].sensitivity);
    }
    CHECK(*f.points.front().sensitivity == 1.0);  // map > 0 covers nearly everything
    CHECK(*f.points.back().sensitivity == 0.0);   // map > 1 covers nothing
  }
}
