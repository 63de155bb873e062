// `stenomap score`: a round trip through files, and its errors.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "framework/util/conventions.h"
#include "framework/io/image_io.h"
#include "tests/eval/hand_built.h"
#include "tests/support.h"

using namespace stenomap;
using test::fill_box;

namespace {

// A map with one detection on truth 1 (in segment 3), one far false positive (in
// segment 4), and truth 2 missed; grades: segment 3 70 %, 4 10 %, 5 60 %.
struct ScoreFiles {
  test::TempDir dir;
  std::string map = dir / "map.mha", truth = dir / "truth.mha", segments = dir / "segments.mha",
              grades = dir / "grades.json", out = dir / "score.json";
  ScoreFiles() {
    const Geometry g = test::grid(40, 12, 10, {0.5, 0.5, 0.8});
    Volume<float> m(g, 0.f);
    Volume<uint8_t> t(g, 0);
    Volume<uint16_t> s(g, 0);
    fill_box<uint16_t>(s, {0, 0, 0}, {19, 11, 9}, 3);
    fill_box<uint16_t>(s, {20, 0, 0}, {29, 11, 9}, 4);
    fill_box<uint16_t>(s, {30, 0, 0}, {39, 11, 9}, 5);
    fill_box<uint8_t>(t, {3, 3, 3}, {6, 6, 6}, 1);
    fill_box<uint8_t>(t, {33, 3, 3}, {36, 6, 6}, 2);
    fill_box(m, {4, 4, 4}, {7, 7, 7}, 0.8f);
    fill_box(m, {24, 5, 5}, {25, 6, 6}, 0.6f);
    write_volume(m, map);
    write_volume(t, truth);
    write_volume(s, segments);
    test::write_file(grades, R"({"segments": [{"id": 3, "name": "pLAD", "reference_grade": 70},
      {"id": 4, "name": "mLAD", "reference_grade": 10}, {"id": 5, "name": "dLAD", "reference_grade": 60}]})");
  }
  std::string all_inputs() const { return map + " --truth " + truth + " --segments " + segments + " --grades " + grades; }
};

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("stenomap score writes regions, segments and FROC with provenance to JSON", "[eval][cli]") {
  ScoreFiles f;
  auto r = test::run_cli("score " + f.all_inputs() + " --froc 0.5,0.7,0.9 --froc-fp-limit 2 --json " + f.out);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("E_FP 1") && Catch::Contains("E_FN 1"));
  nlohmann::json j = nlohmann::json::parse(test::read_file(f.out));
  CHECK(j["threshold"] == kDefaultTConstrict);
  CHECK(j["E_FP"] == 1);
  CHECK(j["E_FN"] == 1);
  CHECK(j["regions"]["detected_regions"].size() == 2);
  CHECK(j["regions"]["truth_regions"][1]["label"] == 2);
  CHECK(j["TP"] == 1);
  CHECK(j["FP"] == 1);
  CHECK(j["FN"] == 1);
  CHECK(j["sensitivity"] == 0.5);
  CHECK(j["ppv"] == 0.5);
  CHECK(j["segments"]["segments"].size() == 3);
  // FROC: T 0.5: (1 FP, 1/2); T 0.7: (0, 1/2); T 0.9: (0, 0). Area up to 2 FP: 0.5.
  REQUIRE(j["froc"]["points"].size() == 3);
  CHECK(j["froc"]["points"][1]["fp_per_dataset"] == 0.0);
  CHECK(j["froc"]["area"] == Approx(0.5));
  CHECK(j["provenance"].contains("code_version"));
  CHECK(j["provenance"]["config"]["regions"]["threshold"] == kDefaultTConstrict);
  CHECK(j["inputs"]["truth"] == f.truth);
}

TEST_CASE("stenomap score options reach the scorers", "[eval][cli]") {
  ScoreFiles f;
  auto r = test::run_cli("score " + f.map + " --truth " + f.truth + " --threshold 0.7 --min-size 2 --json " + f.out);
  REQUIRE(r.exit_code == 0);
  nlohmann::json j = nlohmann::json::parse(test::read_file(f.out));
  CHECK(j["threshold"] == 0.7);
  CHECK(j["E_FP"] == 0);  // the 0.6 false positive is below the threshold
  CHECK_FALSE(j.contains("segments"));
}

TEST_CASE("stenomap score reads an 8-bit map as [0,1]", "[eval][cli]") {
  ScoreFiles f;
  Volume<float> m = read_volume<float>(f.map);
  write_volume(quantize_unit_interval(m), f.dir / "map8.mha");
  auto r = test::run_cli("score " + (f.dir / "map8.mha") + " --truth " + f.truth + " --threshold 0.65 --json " + f.out);
  REQUIRE(r.exit_code == 0);
  nlohmann::json j = nlohmann::json::parse(test::read_file(f.out));
  CHECK(j["E_FP"] == 0);
  CHECK(j["regions"]["detected_regions"][0]["peak"] == Approx(0.8).epsilon(0.01));
}

TEST_CASE("stenomap score errors are one line naming the input, with no output written", "[eval][cli]") {
  ScoreFiles f;
  write_volume(Volume<uint8_t>(test::grid(40, 12, 11, {0.5, 0.5, 0.8}), 0), f.dir / "other_grid.mha");
  {
    Volume<uint16_t> wide(test::grid(40, 12, 10, {0.5, 0.5, 0.8}), 0);
    wide(1, 1, 1) = 300;  // does not fit a uint8 truth label
    write_volume(wide, f.dir / "label300.mha");
  }
  test::write_file(f.dir / "bad_grades.json", R"({"segments": [{"id": 3, "reference_grade": "high"}]})");
  struct Case {
    std::string args;
    int exit_code;
    std::vector<std::string> mentions;
  };
  const std::vector<Case> cases{
      {f.map + " --truth " + (f.dir / "other_grid.mha"), 1, {f.map, "other_grid.mha", "does not match"}},
      {f.map + " --segments " + f.segments, 2, {"--grades"}},
      {f.map, 2, {"--truth"}},
      {f.map + " --truth " + f.truth + " --connectivity 10", 2, {"connectivity", "6, 18 or 26"}},
      {f.map + " --truth " + f.truth + " --threshold 1.5", 2, {"--threshold"}},
      {f.map + " --truth " + (f.dir / "missing.mha"), 1, {"missing.mha"}},
      {f.map + " --truth " + (f.dir / "label300.mha"), 1, {"label300.mha", "holds 300", "0..255"}},
      {f.map + " --segments " + f.segments + " --grades " + (f.dir / "bad_grades.json"), 1,
       {"bad_grades.json", "reference_grade"}},
  };
  for (const Case& c : cases) {
    auto r = test::run_cli("score " + c.args + " --json " + f.out);
    INFO(c.args << "\n" << r.output);
    CHECK(r.exit_code == c.exit_code);
    CHECK(count_lines(r.output) == 1);
    CHECK_THAT(r.output, Catch::StartsWith("stenomap: error: "));
    for (const auto& m : c.mentions) CHECK_THAT(r.output, Catch::Contains(m));
    CHECK_FALSE(std::filesystem::exists(f.out));
  }
}

TEST_CASE("stenomap score --help ends with an example", "[eval][cli]") {
  auto r = test::run_cli("score --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("Example:\n  stenomap score"));
}
