// The `regions` and `segments` scorer plugins: declared parameters, construction by
// name, experiment YAML validation, and agreement with the library functions.
#include <catch2/catch.hpp>

#include "framework/util/conventions.h"
#include "eval/region_score.h"
#include "eval/scorer.h"
#include "eval/segment_score.h"
#include "framework/config/experiment.h"
#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "tests/eval/hand_built.h"

using namespace stenomap;
using namespace stenomap::eval;
using test::fill_box;

namespace {

// A measure so that experiment configs have a pipeline to name.
using DummyMeasure = std::function<int()>;
STENOMAP_REGISTER_PLUGIN(eval_test_measure, (PluginInfo{PluginKind::Measure, "eval_test_measure", "for the scorer tests", {}}),
                         DummyMeasure([] { return 0; }));

std::unique_ptr<Scorer> make(const std::string& name, const std::vector<std::string>& set = {}) {
  const Registry& r = Registry::instance();
  return r.factory<ScorerFactory>(PluginKind::Scorer, name)(r.resolve(PluginKind::Scorer, name, set));
}

const ParamSpec& spec(const std::string& scorer, const std::string& name) {
  for (const ParamSpec& s : Registry::instance().get(PluginKind::Scorer, scorer).params)
    if (s.name == name) return s;
  throw std::logic_error("undeclared " + name);
}

}  // namespace

TEST_CASE("regions and segments are registered scorers with declared detection parameters", "[eval][plugins]") {
  for (const char* scorer : {"regions", "segments"}) {
    INFO(scorer);
    CHECK(std::get<double>(spec(scorer, "threshold").default_value) == kDefaultTConstrict);
    CHECK(std::get<int64_t>(spec(scorer, "connectivity").default_value) == 26);
    CHECK(spec(scorer, "connectivity").type == ParamType::Int);
    CHECK(*spec(scorer, "connectivity").min == 6);
    CHECK(*spec(scorer, "connectivity").max == 26);
    CHECK(std::get<int64_t>(spec(scorer, "min_size").default_value) == 1);
    CHECK(spec(scorer, "tolerance_mm").unit == "mm");
  }
  CHECK(spec("regions", "truth_regions").choices == std::vector<std::string>{"labels", "components"});
  CHECK(spec("segments", "assign").choices == std::vector<std::string>{"peak", "any"});
}

TEST_CASE("an experiment's scoring section validates against the scorer's declaration", "[eval][plugins]") {
  Experiment ok = parse_experiment(
      "datasets: [{image: ct.mha}]\npipeline: {measure: eval_test_measure}\n"
      "scoring: {scorer: regions, params: {threshold: 0.3, connectivity: 18, min_size: 4, tolerance_mm: 1.5}}\n",
      "ok.yaml");
  CHECK(ok.scoring.params.get_float("threshold") == 0.3);
  CHECK(ok.scoring.params.get_int("connectivity") == 18);
  CHECK_THROWS_WITH(parse_experiment("datasets: [{image: ct.mha}]\npipeline: {measure: eval_test_measure}\n"
                                     "scoring: {scorer: regions, params: {threshold: 1.5}}\n",
                                     "bad.yaml"),
                    Catch::Contains("bad.yaml") && Catch::Contains("threshold"));
  CHECK_THROWS_WITH(parse_experiment("datasets: [{image: ct.mha}]\npipeline: {measure: eval_test_measure}\n"
                                     "scoring: {scorer: segments, params: {assign: middle}}\n",
                                     "bad.yaml"),
                    Catch::Contains("assign"));
}

TEST_CASE("a connectivity other than 6, 18 or 26 is refused when the scorer is made", "[eval][plugins]") {
  CHECK_THROWS_WITH(make("regions", {"connectivity=10"}), Catch::Contains("expected 6, 18 or 26"));
  CHECK_NOTHROW(make("regions", {"connectivity=18"}));
}

TEST_CASE("the regions scorer gives the library's score as metrics and detail", "[eval][plugins]") {
  const Geometry g = test::grid(30, 10, 10, {0.5, 0.5, 1.0});
  Volume<float> map(g, 0.f);
  Volume<uint8_t> truth(g, 0);
  fill_box<uint8_t>(truth, {2, 2, 2}, {4, 4, 4}, 1);
  fill_box<uint8_t>(truth, {12, 2, 2}, {14, 4, 4}, 2);
  fill_box(map, {5, 3, 3}, {6, 3, 3}, 0.6f);    // 0.5 mm from truth 1
  fill_box(map, {25, 3, 3}, {27, 4, 4}, 0.9f);  // far
  Score s = make("regions", {"threshold=0.55", "tolerance_mm=0.5"})->score({.map = &map, .truth = &truth});
  RegionScore direct = score_regions(map, truth, {{0.55, Connectivity::Vertex, 1}, 0.5, TruthRegionMode::Labels});
  CHECK(s.metrics["E_FP"] == 1);
  CHECK(s.metrics["E_FN"] == 1);
  CHECK(s.metrics["threshold"] == 0.55);
  CHECK(s.detail == direct.to_json());
  CHECK(make("regions", {"threshold=0.55"})->score({.map = &map, .truth = &truth}).metrics["E_FP"] == 2);
}

TEST_CASE("the segments scorer reports sensitivity and PPV, null when undefined", "[eval][plugins]") {
  const Geometry g = test::grid(10, 4, 4);
  Volume<float> map(g, 0.f);
  Volume<uint16_t> seg(g, 0);
  fill_box<uint16_t>(seg, {0, 0, 0}, {4, 3, 3}, 11);
  fill_box<uint16_t>(seg, {5, 0, 0}, {9, 3, 3}, 12);
  fill_box(map, {1, 1, 1}, {2, 2, 2}, 0.8f);
  SegmentGrades grades = parse_segment_grades(nlohmann::json::parse(R"({"11": 75, "12": 60})"), "g.json");
  Score s = make("segments")->score({.map = &map, .segments = &seg, .grades = &grades});
  CHECK(s.metrics["TP"] == 1);
  CHECK(s.metrics["FN"] == 1);
  CHECK(s.metrics["sensitivity"] == 0.5);
  CHECK(s.metrics["ppv"] == 1.0);
  Volume<float> empty(g, 0.f);
  SegmentGrades negative = parse_segment_grades(nlohmann::json::parse(R"({"11": 10})"), "g.json");
  Score none = make("segments")->score({.map = &empty, .segments = &seg, .grades = &negative});
  CHECK(none.metrics["sensitivity"].is_null());
  CHECK(none.metrics["ppv"].is_null());
}

TEST_CASE("a scorer without its reference, or with a reference on another grid, says which input is wrong",
          "[eval][plugins]") {
  Volume<float> map(test::grid(8, 8, 8), 0.f);
  Volume<uint8_t> other(test::grid(8, 8, 9), 0);
  CHECK_THROWS_WITH(make("regions")->score({.map = &map}), Catch::Contains("truth"));
  CHECK_THROWS_WITH(make("segments")->score({.map = &map}), Catch::Contains("segments"));
  ScoreInput in{.map = &map, .truth = &other, .map_name = "m.mha", .truth_name = "t.mha"};
  CHECK_THROWS_WITH(make("regions")->score(in), Catch::Contains("m.mha") && Catch::Contains("t.mha"));
}
