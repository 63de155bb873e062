#include <catch2/catch.hpp>

#include "framework/registry/registry.h"
#include "framework/util/error.h"

using namespace stenomap;

namespace {
using TestFactory = std::function<double(const ParamSet&)>;
const PluginInfo kInfo{PluginKind::Scorer, "test_scorer_for_registry", "a scorer used by the registry tests",
                       {float_param("threshold", 0.5, 0.0, 1.0, "", "detection threshold"),
                        int_param("connectivity", 26, 6, 26, "", "neighbourhood"),
                        choice_param("mode", "regions", {"regions", "voxels"}, "what is counted"),
                        float_list_param("sigmas", {1.0, 2.0}, 0.0, 10.0, "mm", "scales"),
                        bool_param("bright", true, "bright structures")}};
STENOMAP_REGISTER_PLUGIN(registry_test, kInfo, TestFactory([](const ParamSet& p) { return p.get_float("threshold") * 2; }));
}  // namespace

TEST_CASE("a registered plugin is found by kind and name and builds from its resolved parameters", "[registry]") {
  auto& r = Registry::instance();
  REQUIRE(r.find(PluginKind::Scorer, "test_scorer_for_registry") != nullptr);
  CHECK(r.find(PluginKind::Measure, "test_scorer_for_registry") == nullptr);
  ParamSet p = r.resolve(PluginKind::Scorer, "test_scorer_for_registry", {"threshold=0.25"});
  CHECK(r.factory<TestFactory>(PluginKind::Scorer, "test_scorer_for_registry")(p) == Approx(0.5));
}

TEST_CASE("defaults come from the declaration and --set overrides are typed and range-checked", "[registry]") {
  ParamSet p(kInfo.params);
  CHECK(p.get_float("threshold") == 0.5);
  CHECK(p.get_int("connectivity") == 26);
  CHECK(p.get_string("mode") == "regions");
  CHECK(p.get_floats("sigmas") == std::vector<double>{1.0, 2.0});
  CHECK(p.get_bool("bright"));
  p.apply_assignment("sigmas=[0.5, 1.5,3]");
  CHECK(p.get_floats("sigmas") == std::vector<double>{0.5, 1.5, 3.0});
  p.apply_assignment("bright=false");
  CHECK_FALSE(p.get_bool("bright"));
  CHECK_THROWS_AS(p.apply_assignment("threshold=1.5"), ParamProblem);
  CHECK_THROWS_AS(p.apply_assignment("connectivity=7.5"), ParamProblem);
  CHECK_THROWS_AS(p.apply_assignment("mode=pixels"), ParamProblem);
  CHECK_THROWS_AS(p.apply_assignment("threshold=abc"), ParamProblem);
  CHECK_THROWS_AS(p.apply_assignment("noequals"), ParamProblem);
}

TEST_CASE("an unknown parameter or plugin names the closest valid one", "[registry]") {
  ParamSet p(kInfo.params);
  try {
    p.apply_assignment("treshold=0.3");
    FAIL("expected a problem");
  } catch (const ParamProblem& e) {
    CHECK(e.message.find("did you mean 'threshold'") != std::string::npos);
  }
  try {
    Registry::instance().get(PluginKind::Scorer, "test_scorer_for_registri");
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(e.exit_code() == 2);
    CHECK(std::string(e.what()).find("did you mean 'test_scorer_for_registry'") != std::string::npos);
  }
}

TEST_CASE("closest_name gives no hint for names far from every candidate", "[registry]") {
  CHECK(closest_name("zzzzzzzz", {"threshold", "mode"}).empty());
  CHECK(closest_name("Mode", {"threshold", "mode"}) == "mode");
}
