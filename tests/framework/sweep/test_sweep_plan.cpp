#include <catch2/catch.hpp>

#include <set>

#include "framework/config/experiment.h"
#include "framework/registry/registry.h"
#include "framework/sweep/sweep_plan.h"

using namespace stenomap;

namespace {
using Dummy = int;
STENOMAP_REGISTER_PLUGIN(sweep_test_measure,
                         (PluginInfo{PluginKind::Measure, "sweep_test_measure", "test",
                                     {float_param("a", 1, 0, 10, "", ""), int_param("w", 3, 1, 31, "", "")}}),
                         Dummy(0));
STENOMAP_REGISTER_PLUGIN(sweep_test_scorer,
                         (PluginInfo{PluginKind::Scorer, "sweep_test_scorer", "test", {float_param("threshold", 0.5, 0, 1, "", "")}}),
                         Dummy(0));
STENOMAP_REGISTER_PLUGIN(sweep_test_suite, (PluginInfo{PluginKind::Phantom, "sweep_test_suite", "test", {}}), Dummy(0));

Experiment experiment(const std::string& mode) {
  return parse_experiment("datasets: [sweep_test_suite]\npipeline: {measure: sweep_test_measure}\n"
                          "scoring: {scorer: sweep_test_scorer}\nsweep:\n  mode: " + mode +
                              "\n  axes:\n    - {param: a, values: [1, 2, 3]}\n    - {param: scoring.threshold, values: [0.1, 0.2, 0.3]}\n",
                          "x.yaml");
}
}  // namespace

TEST_CASE("a grid sweep gives every combination, the last axis fastest, with stable ids", "[sweep]") {
  auto points = expand_points(experiment("grid"));
  REQUIRE(points.size() == 9);
  CHECK(points[0].id == "p0000");
  CHECK(points[1].pipeline.get_float("a") == 1);
  CHECK(points[1].scoring.get_float("threshold") == 0.2);
  CHECK(points[3].pipeline.get_float("a") == 2);
  CHECK(points[8].values == nlohmann::json{{"a", 3.0}, {"scoring.threshold", 0.3}});
  CHECK(points[8].pipeline.get_int("w") == 3);  // unswept parameters keep their values
  // Points that differ only in scoring share the pipeline (the runner reuses the map).
  CHECK(pipeline_key(points[0]) == pipeline_key(points[2]));
  CHECK(pipeline_key(points[0]) != pipeline_key(points[3]));
}

TEST_CASE("a zip sweep pairs the axes element-wise", "[sweep]") {
  auto points = expand_points(experiment("zip"));
  REQUIRE(points.size() == 3);
  CHECK(points[2].pipeline.get_float("a") == 3);
  CHECK(points[2].scoring.get_float("threshold") == 0.3);
}

TEST_CASE("shards partition the (dataset, point) pairs exactly once", "[sweep]") {
  for (size_t pairs : {1u, 7u, 54u}) {
    for (size_t n : {1u, 2u, 3u, 8u}) {
      std::multiset<size_t> seen;
      for (size_t i = 1; i <= n; ++i) {
        Shard s = Shard::parse(std::to_string(i) + "/" + std::to_string(n));
        for (size_t p = 0; p < pairs; ++p)
          if (s.contains(p, pairs)) seen.insert(p);
      }
      REQUIRE(seen.size() == pairs);
      for (size_t p = 0; p < pairs; ++p) REQUIRE(seen.count(p) == 1);
    }
  }
  CHECK_THROWS(Shard::parse("0/2"));
  CHECK_THROWS(Shard::parse("3/2"));
  CHECK_THROWS(Shard::parse("x"));
}
