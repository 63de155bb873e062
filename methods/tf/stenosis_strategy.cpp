#include "methods/tf/stenosis_strategy.h"

#include "framework/registry/registry.h"
#include "framework/render/classification.h"
#include "framework/util/conventions.h"
#include "framework/util/error.h"

namespace stenomap::tf {

// eqs. (3.12)-(3.14): colour replaced above T_constrict, opacity times delta + (1 - delta) S_map.
render::Rgba StenosisClassification::operator()(render::Rgba c, float s_map) const {
  if (s_map > t_constrict) c.r = constrict_color[0], c.g = constrict_color[1], c.b = constrict_color[2];
  c.a *= delta + (1 - delta) * s_map;
  return c;
}

namespace {

using namespace stenomap::render;

class StenosisStrategy : public ClassificationStrategy {
 public:
  StenosisStrategy(StenosisClassification rule, Volume<uint8_t> map) : rule_(rule), map_(std::move(map)) {}

  std::vector<AuxiliaryVolume> volumes() const override { return {{"stenosis_map", map_, true}}; }
  std::vector<StrategyUniform> uniforms() const override {
    const auto& c = rule_.constrict_color;
    return {{"delta", {rule_.delta}}, {"t_constrict", {rule_.t_constrict}}, {"constrict_color", {c[0], c[1], c[2]}}};
  }
  std::string glsl() const override {
    return R"(vec4 classify(float intensity, vec3 pos) {
  vec4 c = tf1d(intensity);
  float s = texture(stenosis_map, pos).r;
  if (s > t_constrict) c.rgb = constrict_color;          // (3.12)
  c.a *= delta + (1.0 - delta) * s;                       // (3.13), (3.14)
  return c;
}
)";
  }
  Rgba classify(float intensity, const Vec3& pos, const SampleContext& ctx) const override {
    return rule_(ctx.tf1d(intensity), ctx.sample(0, pos));
  }

 private:
  StenosisClassification rule_;
  Volume<uint8_t> map_;
};

std::unique_ptr<ClassificationStrategy> make_stenosis(const ParamSet& p, const ClassificationInputs& in) {
  if (!in.stenosis_map) throw usage_error("strategy stenosis", "needs a stenosis map (--map <map.mha>)");
  StenosisClassification rule;
  rule.delta = float(p.get_float("delta"));
  rule.t_constrict = float(p.get_float("t_constrict"));
  const auto& c = p.get_floats("constrict_color");
  if (c.size() != 3) throw usage_error("constrict_color", "expected three components r,g,b in [0,1]");
  rule.constrict_color = {float(c[0]), float(c[1]), float(c[2])};
  return std::make_unique<StenosisStrategy>(rule, quantize_unit_interval(*in.stenosis_map));
}

STENOMAP_REGISTER_PLUGIN(
    stenosis,
    (PluginInfo{PluginKind::TransferFunction, "stenosis",
                "stenosis-based classification with opacity modulation, eqs. (3.12)-(3.14)",
                {float_param("delta", 1.0, 0.0, 1.0, "", "modulation base: alpha *= delta + (1 - delta) S_map (3.14)"),
                 float_param("t_constrict", kDefaultTConstrict, 0.0, 1.0, "", "S_map above this is drawn in the constriction colour (3.12)"),
                 float_list_param("constrict_color", {0.0, 0.0, 1.0}, 0.0, 1.0, "",
                                  "C_constrict, r,g,b (blue as in Figure 3.9)")},
                {"stenosis_map"}}),
    TransferFunctionFactory(make_stenosis));

}  // namespace
}  // namespace stenomap::tf
