// Lesion-level scoring on hand-built truth and lesion lists.
#include <catch2/catch.hpp>

#include "eval/lesion_score.h"

using namespace stenomap::eval;

namespace {
TruthStenosis truth(double z, double degree, double length = 5) {
  TruthStenosis t;
  t.centre_mm = {0, 0, z};
  t.length_mm = length;
  t.degree = degree;
  t.significant = degree >= 0.5;
  return t;
}
DetectedLesion lesion(double z, double degree, double length = 3) {
  DetectedLesion l;
  l.centre_mm = {0, 0, z};
  l.length_mm = length;
  l.degree = degree;
  return l;
}
}  // namespace

TEST_CASE("lesion scoring counts hits, misses and false lesions at a threshold", "[eval][lesions]") {
  // Truth: 70 % at z 0, 50 % at z 40, 30 % at z 80 (insignificant).
  const std::vector<TruthStenosis> t{truth(0, 0.7), truth(40, 0.5), truth(80, 0.3)};
  // Found: 0.6 at z 1.5 (hit), nothing at 40 (miss), 0.55 at z 80.5 (on the 30 %: a false
  // significant lesion), 0.8 at z 120 (nothing there), 0.2 at z 41 (below T: not positive).
  const std::vector<DetectedLesion> l{lesion(1.5, 0.6), lesion(80.5, 0.55), lesion(120, 0.8), lesion(41, 0.2)};
  const LesionScore s = score_lesions(t, l, 0.5, 2.0);
  CHECK(s.tp == 1);
  CHECK(s.fn == 1);
  CHECK(s.fp == 2);
  CHECK(s.sensitivity == Approx(0.5));
  CHECK(s.ppv == Approx(1.0 / 3));
  // Matched pairs: (70, 60), (50, 20), (30, 55): |errors| 10, 30, 25 points.
  CHECK(s.matched == 3);
  CHECK(s.degree_error_points == Approx((10 + 30 + 25) / 3.0));
  // Grades: truth 70 -> est 60 (3 -> 2), 50 -> 20 (2 -> 0), 30 -> 55 (1 -> 2), unmatched 80 (0 -> 3).
  CHECK(s.grades[3][2] == 1);
  CHECK(s.grades[2][0] == 1);
  CHECK(s.grades[1][2] == 1);
  CHECK(s.grades[0][3] == 1);
}

TEST_CASE("matching: a lesion is matched once, to the nearest stenosis within half the length plus the tolerance",
          "[eval][lesions]") {
  const std::vector<TruthStenosis> t{truth(0, 0.7, 4), truth(6, 0.6, 4)};
  const std::vector<DetectedLesion> l{lesion(5.5, 0.7, 2)};
  const auto m = match_lesions(t, l, 2.0);
  REQUIRE(m.size() == 1);
  CHECK(m[0].truth == 1);
  // Beyond 4 / 2 + 2 mm: no match.
  CHECK(match_lesions({truth(0, 0.7, 4)}, {lesion(4.01, 0.7, 2)}, 2.0).empty());
  CHECK(match_lesions({truth(0, 0.7, 4)}, {lesion(3.99, 0.7, 2)}, 2.0).size() == 1);
}

TEST_CASE("weighted kappa: 1 for perfect agreement, the hand-computed value otherwise", "[eval][lesions]") {
  std::array<std::array<int, 4>, 4> perfect{};
  perfect[0][0] = 3, perfect[1][1] = 2, perfect[3][3] = 4;
  CHECK(weighted_kappa(perfect) == Approx(1.0));
  // n = 10, two disagreements of one grade (weight 1/3): observed 1/15; rows 4,2,3,1 and
  // columns 3,3,2,2 give an expected weighted disagreement of 0.4: kappa = 1 - (1/15)/0.4.
  const std::array<std::array<int, 4>, 4> t{{{3, 1, 0, 0}, {0, 2, 0, 0}, {0, 0, 2, 1}, {0, 0, 0, 1}}};
  CHECK(weighted_kappa(t) == Approx(5.0 / 6.0));
}

TEST_CASE("pooled scores sum the counts and recompute the ratios", "[eval][lesions]") {
  const auto a = score_lesions({truth(0, 0.7)}, {lesion(0, 0.7)}, 0.5, 2.0);
  const auto b = score_lesions({truth(0, 0.7)}, {lesion(50, 0.7)}, 0.5, 2.0);
  const auto p = pool({a, b});
  CHECK(p.tp == 1);
  CHECK(p.fn == 1);
  CHECK(p.fp == 1);
  CHECK(p.sensitivity == Approx(0.5));
  CHECK(p.ppv == Approx(0.5));
}
