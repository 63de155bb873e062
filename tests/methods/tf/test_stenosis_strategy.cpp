#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "methods/tf/stenosis_strategy.h"
#include "tests/framework/render/render_fixtures.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

std::shared_ptr<const ClassificationStrategy> stenosis(double delta, double t = 0.3) {
  ClassificationInputs in;
  in.stenosis_map = tubes64().map;
  return make_strategy("stenosis", {fmt::format("delta={}", delta), fmt::format("t_constrict={}", t)}, in);
}

RenderScene scene_with(std::shared_ptr<const ClassificationStrategy> s) { return {tubes64().intensity, lumen_tf(), std::move(s)}; }

}  // namespace

TEST_CASE("eq. 3.12: above T_constrict the colour is C_constrict, at or below it the TF colour") {
  tf::StenosisClassification rule;
  rule.t_constrict = 0.4f;
  rule.constrict_color = {0.1f, 0.2f, 0.9f};
  Rgba tf{0.8f, 0.7f, 0.6f, 0.5f};
  Rgba above = rule(tf, 0.41f), at = rule(tf, 0.4f);
  CHECK(above.r == Approx(0.1));
  CHECK(above.b == Approx(0.9));
  CHECK(at.r == Approx(0.8));
  CHECK(at.b == Approx(0.6));
}

TEST_CASE("eqs. 3.13-3.14: opacity is TF_alpha times delta + (1 - delta) S_map") {
  tf::StenosisClassification rule;
  rule.delta = 0.3f;
  Rgba tf{1, 1, 1, 0.8f};
  CHECK(rule(tf, 0.0f).a == Approx(0.8 * 0.3));
  CHECK(rule(tf, 0.5f).a == Approx(0.8 * (0.3 + 0.7 * 0.5)));
  CHECK(rule(tf, 1.0f).a == Approx(0.8));
  rule.delta = 1.0f;
  CHECK(rule(tf, 0.2f).a == Approx(0.8));  // delta = 1: no modulation
}

TEST_CASE("the tf plugins are registered with their declared parameters") {
  const auto& reg = Registry::instance();
  REQUIRE(reg.find(PluginKind::TransferFunction, "tf1d"));
  const PluginInfo* s = reg.find(PluginKind::TransferFunction, "stenosis");
  REQUIRE(s);
  std::vector<std::string> names;
  for (const auto& p : s->params) names.push_back(p.name);
  CHECK(names == std::vector<std::string>{"delta", "t_constrict", "constrict_color"});
  ParamSet defaults(s->params);
  CHECK(defaults.get_floats("constrict_color") == std::vector<double>{0, 0, 1});
}

TEST_CASE("the stenosis strategy needs a map and refuses a delta outside [0,1]") {
  CHECK_THROWS_WITH(make_strategy("stenosis", {}, ClassificationInputs{}), Catch::Contains("stenosis map"));
  ClassificationInputs in;
  in.stenosis_map = tubes64().map;
  CHECK_THROWS_WITH(make_strategy("stenosis", {"delta=1.5"}, in), Catch::Contains("delta"));
}

TEST_CASE("GL and CPU agree on stenosis-based classification") {
  for (double delta : {1.0, 0.3}) {
    INFO("delta " << delta);
    require_backends_agree(scene_with(stenosis(delta)), small_view());
  }
}

TEST_CASE("delta = 0.3 shows more constriction-coloured pixels than delta = 1.0 on the three-stenosis scene") {
  for (Backend b : {Backend::Cpu, Backend::Gl}) {
    INFO(to_string(b));
    size_t opaque = test::constriction_coloured_pixels(render_with(b, scene_with(stenosis(1.0)), small_view()));
    size_t modulated = test::constriction_coloured_pixels(render_with(b, scene_with(stenosis(0.3)), small_view()));
    INFO("delta 1.0: " << opaque << " px, delta 0.3: " << modulated << " px");
    CHECK(modulated > opaque);
  }
}

TEST_CASE("tf1d and stenosis with delta = 1 and T_constrict = 1 render the same image") {
  ClassificationInputs in;
  in.stenosis_map = tubes64().map;
  auto plain = make_strategy("tf1d", {}, in);
  Image a = render_with(Backend::Cpu, scene_with(std::move(plain)), small_view());
  Image b = render_with(Backend::Cpu, scene_with(stenosis(1.0, 1.0)), small_view());
  CHECK(compare(a, b).max_abs == 0);
}

TEST_CASE("the stenosis strategy's default T_constrict is the one the scorers use") {
  ParamSet defaults(Registry::instance().get(PluginKind::TransferFunction, "stenosis").params);
  CHECK(defaults.get_float("t_constrict") == kDefaultTConstrict);
  CHECK(tf::StenosisClassification{}.t_constrict == float(kDefaultTConstrict));
}
