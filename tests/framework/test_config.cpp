#include <catch2/catch.hpp>

#include "framework/config/experiment.h"
#include "framework/registry/registry.h"
#include "framework/util/error.h"

using namespace stenomap;

namespace {
using Dummy = int;
STENOMAP_REGISTER_PLUGIN(config_test_measure,
                         (PluginInfo{PluginKind::Measure, "config_test_measure", "test measure",
                                     {float_param("T_noise", 0.0035, 0.0, 1.0, "", "noise floor"),
                                      int_param("window", 13, 3, 31, "voxels", "window")}}),
                         Dummy(0));
STENOMAP_REGISTER_PLUGIN(config_test_phantom, (PluginInfo{PluginKind::Phantom, "config_test_suite", "test suite", {}}), Dummy(0));
STENOMAP_REGISTER_PLUGIN(config_test_scorer,
                         (PluginInfo{PluginKind::Scorer, "config_test_scorer", "test scorer",
                                     {float_param("threshold", 0.5, 0.0, 1.0, "", "threshold")}}),
                         Dummy(0));

// The message of the usage error that parsing `text` gives.
std::string error_of(const std::string& text) {
  try {
    parse_experiment(text, "exp.yaml");
  } catch (const Error& e) {
    CHECK(e.exit_code() == 2);
    return e.subject() + ": " + e.reason();
  }
  FAIL("expected a usage error");
  return "";
}
}  // namespace

TEST_CASE("a valid experiment resolves defaults, sweep ranges and scoring", "[config]") {
  Experiment ex = parse_experiment(R"(
name: demo
datasets: [config_test_suite]
pipeline: {measure: config_test_measure, params: {window: 11}}
scoring: {scorer: config_test_scorer}
sweep:
  axes:
    - {param: T_noise, from: 0.0025, to: 0.0045, step: 0.001}
    - {param: scoring.threshold, values: [0.3, 0.5]}
outputs: {table: {column: T_noise}}
)",
                                   "exp.yaml");
  CHECK(ex.name == "demo");
  CHECK(ex.pipeline.params.get_int("window") == 11);
  CHECK(ex.pipeline.params.get_float("T_noise") == 0.0035);
  REQUIRE(ex.axes.size() == 2);
  REQUIRE(ex.axes[0].values.size() == 3);
  CHECK(std::get<double>(ex.axes[0].values[2]) == Approx(0.0045));
  CHECK(ex.axes[1].target == "scoring");
  CHECK(ex.resolved()["pipeline"]["params"]["T_noise"] == 0.0035);
}

TEST_CASE("config errors name file, line and column and what was expected", "[config]") {
  CHECK(error_of("datasets: [config_test_suite\npipeline: {}") .find("exp.yaml:") == 0);
  CHECK(error_of("datasets: [config_test_suite\n").find("YAML syntax error") != std::string::npos);
  CHECK(error_of("datasets: [config_test_suite]\npipelin: {measure: config_test_measure}\n") ==
        "exp.yaml:2:1: unknown key 'pipelin' in the experiment (did you mean 'pipeline'?)");
  CHECK(error_of("datasets: [config_test_suite]\npipeline: {measure: config_test_measure, params: {window: abc}}\n") ==
        "exp.yaml:2:59: window: 'abc' is not an integer");
  CHECK(error_of("datasets: [config_test_suite]\npipeline: {measure: config_test_measure, params: {T_noise: 3}}\n") ==
        "exp.yaml:2:60: T_noise: value 3 is out of range, expected [0, 1]");
  CHECK(error_of("datasets: [config_test_suite]\npipeline: {measure: config_test_measur}\n") ==
        "exp.yaml:2:21: unknown measure plugin 'config_test_measur' (did you mean 'config_test_measure'?)");
  CHECK(error_of("datasets: [nosuchsuite]\npipeline: {measure: config_test_measure}\n").find("exp.yaml:1:12: unknown phantom or suite") == 0);
  CHECK(error_of("datasets: [config_test_suite]\n").find("missing 'pipeline'") != std::string::npos);
  CHECK(error_of("datasets: [config_test_suite]\npipeline: {measure: config_test_measure}\nseed: x\n") ==
        "exp.yaml:3:7: 'seed' must be an integer, got 'x'");
  CHECK(error_of("datasets: [config_test_suite]\npipeline: {measure: config_test_measure}\nsweep: {axes: [{param: T_nois, values: [1]}]}\n")
            .find("has no parameter 'T_nois' (did you mean 'T_noise'?)") != std::string::npos);
}
