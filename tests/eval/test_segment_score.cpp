// Per-segment detection, eq. (3.16)-(3.17), on a small synthetic segment volume.
#include <catch2/catch.hpp>

#include "eval/segment_score.h"
#include "framework/util/error.h"
#include "tests/eval/hand_built.h"

using namespace stenomap;
using namespace stenomap::eval;
using test::fill_box;

namespace {

// Four segments as slabs along x (ids 1..4, 5 voxels each, spacing 0.5 mm), a gap
// of unlabelled voxels at x = 20..23.
struct SegmentScene {
  Volume<float> map{test::grid(24, 6, 6, {0.5, 0.5, 0.5}), 0.f};
  Volume<uint16_t> segments{test::grid(24, 6, 6, {0.5, 0.5, 0.5}), 0};
  SegmentScene() {
    for (uint16_t id = 1; id <= 4; ++id) fill_box<uint16_t>(segments, {5 * (id - 1), 0, 0}, {5 * id - 1, 5, 5}, id);
  }
};

// Segment 1: 70 % (positive), 2: 20 %, 3: exactly 50 % (positive), 4: 0 %, 5: 80 %
// (positive, absent from the volume: never detectable).
SegmentGrades grades() {
  return parse_segment_grades(nlohmann::json::parse(R"({"segments": [
      {"id": 1, "name": "pLAD", "reference_grade": 70}, {"id": 2, "name": "mLAD", "reference_grade": 20},
      {"id": 3, "name": "dLAD", "reference_grade": 50}, {"id": 4, "name": "D1", "reference_grade": 0},
      {"id": 5, "name": "pRCA", "reference_grade": 80}]})"),
                              "grades.json");
}

SegmentScoreOptions with(SegmentAssignment a = SegmentAssignment::Peak, double tolerance_mm = 0) {
  return {{0.5, Connectivity::Vertex, 1}, a, tolerance_mm};
}

const SegmentOutcome& outcome(const SegmentScore& s, int id) {
  for (const auto& e : s.segments)
    if (e.reference.id == id) return e;
  throw std::logic_error("no such segment");
}

}  // namespace

TEST_CASE("segment outcomes give TP, FP, FN, TN, sensitivity (3.16) and PPV (3.17)", "[eval][segments]") {
  SegmentScene s;
  fill_box(s.map, {1, 2, 2}, {2, 3, 3}, 0.9f);  // in segment 1: TP
  fill_box(s.map, {6, 2, 2}, {7, 3, 3}, 0.9f);  // in segment 2: FP
  SegmentScore r = score_segments(s.map, s.segments, grades(), with());
  CHECK(r.tp == 1);
  CHECK(r.fp == 1);
  CHECK(r.fn == 2);  // segment 3 (50 % counts as positive) and segment 5
  CHECK(r.tn == 1);
  CHECK(r.sensitivity().value() == Approx(1.0 / 3));
  CHECK(r.ppv().value() == Approx(0.5));
  CHECK(std::string(outcome(r, 1).outcome()) == "TP");
  CHECK(std::string(outcome(r, 2).outcome()) == "FP");
  CHECK(std::string(outcome(r, 3).outcome()) == "FN");
  CHECK(std::string(outcome(r, 4).outcome()) == "TN");
  CHECK(outcome(r, 1).regions == std::vector<int>{1});
}

TEST_CASE("a region across two segments lies in its peak's segment, or in both with assign=any", "[eval][segments]") {
  SegmentScene s;
  fill_box(s.map, {13, 2, 2}, {16, 2, 2}, 0.7f);  // x 13-14 in segment 3, 15-16 in segment 4
  s.map(16, 2, 2) = 0.9f;                          // the peak, in segment 4
  SegmentScore peak = score_segments(s.map, s.segments, grades(), with(SegmentAssignment::Peak));
  CHECK_FALSE(outcome(peak, 3).algorithm_positive);
  CHECK(outcome(peak, 4).algorithm_positive);
  CHECK(peak.tp == 0);
  CHECK(peak.fp == 1);
  SegmentScore any = score_segments(s.map, s.segments, grades(), with(SegmentAssignment::Any));
  CHECK(outcome(any, 3).algorithm_positive);
  CHECK(outcome(any, 4).algorithm_positive);
  CHECK(any.tp == 1);
  CHECK(any.fp == 1);
}

TEST_CASE("a peak outside every segment is assigned to the nearest segment within the tolerance", "[eval][segments]") {
  SegmentScene s;
  fill_box<uint16_t>(s.segments, {15, 0, 0}, {23, 5, 5}, 0);  // nothing beyond segment 3
  s.map(16, 3, 3) = 0.9f;                                      // 2 voxels = 1 mm past segment 3
  CHECK(score_segments(s.map, s.segments, grades(), with(SegmentAssignment::Peak, 0.9)).regions_outside_segments == 1);
  SegmentScore r = score_segments(s.map, s.segments, grades(), with(SegmentAssignment::Peak, 1.0));
  CHECK(r.regions_outside_segments == 0);
  CHECK(std::string(outcome(r, 3).outcome()) == "TP");
}

TEST_CASE("0/0 ratios are undefined and written as null", "[eval][segments]") {
  SegmentScene s;
  SegmentGrades negatives = parse_segment_grades(nlohmann::json::parse(R"({"2": 10, "4": 0})"), "g.json");
  SegmentScore r = score_segments(s.map, s.segments, negatives, with());
  CHECK(r.tn == 2);
  CHECK_FALSE(r.sensitivity().has_value());
  CHECK_FALSE(r.ppv().has_value());
  nlohmann::json j = r.to_json();
  CHECK(j["sensitivity"].is_null());
  CHECK(j["ppv"].is_null());
  CHECK(j["specificity"] == 1.0);
}

TEST_CASE("detections in ungraded segments are reported, not counted", "[eval][segments]") {
  SegmentScene s;
  fill_box(s.map, {16, 2, 2}, {17, 3, 3}, 0.9f);  // segment 4
  SegmentGrades only_1_and_2 = parse_segment_grades(nlohmann::json::parse(R"({"1": 70, "2": 0})"), "g.json");
  SegmentScore r = score_segments(s.map, s.segments, only_1_and_2, with());
  CHECK(r.fp == 0);
  CHECK(r.fn == 1);
  CHECK(r.unscored_segments == std::vector<int>{4});
}

TEST_CASE("grades are read in the phantom formats and as an id-to-grade map", "[eval][segments]") {
  SegmentGrades a = grades();
  REQUIRE(a.segments.size() == 5);
  CHECK(a.segments[0].name == "pLAD");
  CHECK(a.segments[2].grade == 50);
  SegmentGrades phantom = parse_segment_grades(nlohmann::json::parse(R"({"grid": {}, "segments": [
      {"id": 6, "name": "pLAD", "vessel": "LAD", "reference_grade_percent": 72.5}, {"id": 9, "name": "D1"}]})"),
                                               "phantom.json");
  REQUIRE(phantom.segments.size() == 1);  // D1 has no grade: not scored
  CHECK(phantom.segments[0].grade == 72.5);
  SegmentGrades b = parse_segment_grades(nlohmann::json::parse(R"({"7": 30, "3": 90})"), "g.json");
  REQUIRE(b.segments.size() == 2);
  CHECK(b.segments[0].id == 3);  // sorted by id
  CHECK(b.segments[1].grade == 30);
}

TEST_CASE("bad grades name the file and the entry", "[eval][segments]") {
  auto message = [](const char* text) {
    try {
      parse_segment_grades(nlohmann::json::parse(text), "grades.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(message(R"({"segments": [{"id": 3}]})"), Catch::Contains("grades.json") && Catch::Contains("no entry"));
  CHECK_THAT(message(R"({"segments": [{"name": "pLAD", "reference_grade": 50}]})"), Catch::Contains("segments[0]"));
  CHECK_THAT(message(R"({"segments": [{"id": 3, "reference_grade": 150}]})"), Catch::Contains("reference_grade"));
  CHECK_THAT(message(R"({"segments": [{"id": 0, "reference_grade": 50}]})"), Catch::Contains("segments[0].id"));
  CHECK_THAT(message(R"({"x": 50})"), Catch::Contains("key 'x'"));
  CHECK_THAT(message(R"({"3": 50, "03": 20})"), Catch::Contains("segment 3 is graded twice"));
  CHECK_THAT(message("[1, 2]"), Catch::Contains("grades.json"));
}
