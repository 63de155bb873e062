#include <catch2/catch.hpp>

#include "framework/util/error.h"
#include "methods/texture/explore_config.h"

using namespace stenomap;
using namespace stenomap::texture;

namespace {
const char* kValid = R"(name: t
tf1d:
  opacity: [[10, 0], [20, 0.5], [80, 0.5], [90, 0]]
features: {r_max: 4, bins: 8, aggregation: averaged}
axes: [mean, std, entropy]
invert: [std]
ranges: {std: [0, 30]}
selection:
  method: brush
  brush: {std: [9, 100]}
)";
}  // namespace

TEST_CASE("an explore config is read with its defaults filled in", "[explore][config]") {
  ExploreConfig c = parse_explore_config(kValid, "cfg.yaml");
  REQUIRE(c.features.growing.r_max == 4);
  REQUIRE(c.features.discretisation.bins == 8);
  REQUIRE(c.features.aggregation == Aggregation::Averaged);
  REQUIRE(c.pcp.axes == std::vector<std::string>{"mean", "std", "entropy"});
  REQUIRE(c.selection.method == SelectionMethod::Brush);
  REQUIRE(c.selection.brush.at("std") == std::array<double, 2>{9, 100});
  REQUIRE(c.tf1d.evaluate(50).a == Approx(0.5));
  REQUIRE(c.tf1d.evaluate(5).a == 0);
  REQUIRE(c.resolved()["selection"]["method"] == "brush");
}

TEST_CASE("explore config errors name the file, the line and the key", "[explore][config]") {
  std::string text = kValid;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  REQUIRE_THROWS_WITH(parse_explore_config(with("axes:", "axis:"), "cfg.yaml"),
                      Catch::Contains("cfg.yaml:5:1") && Catch::Contains("unknown key 'axis'") &&
                          Catch::Contains("did you mean 'axes'"));
  REQUIRE_THROWS_WITH(parse_explore_config(with("entropy]", "entropie]"), "cfg.yaml"),
                      Catch::Contains("cfg.yaml:5") && Catch::Contains("unknown feature 'entropie'"));
  REQUIRE_THROWS_WITH(parse_explore_config(with("method: brush", "method: lasso"), "cfg.yaml"),
                      Catch::Contains("'selection.method' must be roi, brush or kmeans"));
  REQUIRE_THROWS_WITH(parse_explore_config(with("r_max: 4", "r_max: 0"), "cfg.yaml"),
                      Catch::Contains("'features.r_max' must be in [1, 32]"));
  REQUIRE_THROWS_WITH(parse_explore_config("selection: {method: kmeans}\n", "cfg.yaml"), Catch::Contains("missing 'tf1d'"));
  try {
    parse_explore_config(with("[9, 100]", "[100, 9]"), "cfg.yaml");
    FAIL("a reversed brush range was accepted");
  } catch (const Error& e) {
    REQUIRE(e.exit_code() == 2);
    REQUIRE(std::string(e.what()).find("low <= high") != std::string::npos);
  }
}
