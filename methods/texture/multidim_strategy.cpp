// multidim: the multi-dimensional TF of §4.4-4.5 for the ray casters. Voxels selected in
// feature space (ROI cube, brush or k-means; a label volume) take the highlight colour
// with the 1D TF's opacity; the rest keep the 1D TF, opacity times context_opacity.
#include "framework/registry/registry.h"
#include "framework/render/classification.h"
#include "framework/util/error.h"

namespace stenomap::texture {
namespace {

using namespace stenomap::render;

class MultidimStrategy : public ClassificationStrategy {
 public:
  MultidimStrategy(Volume<uint8_t> selection, std::array<float, 3> highlight, float context_opacity)
      : selection_(std::move(selection)), highlight_(highlight), context_opacity_(context_opacity) {}

  std::vector<AuxiliaryVolume> volumes() const override { return {{"selection", selection_, false}}; }
  std::vector<StrategyUniform> uniforms() const override {
    return {{"highlight_color", {highlight_[0], highlight_[1], highlight_[2]}}, {"context_opacity", {context_opacity_}}};
  }
  std::string glsl() const override {
    return R"(vec4 classify(float intensity, vec3 pos) {
  vec4 c = tf1d(intensity);
  if (texture(selection, pos).r > 0.5) return vec4(highlight_color, c.a);
  return vec4(c.rgb, c.a * context_opacity);
}
)";
  }
  Rgba classify(float intensity, const Vec3& pos, const SampleContext& ctx) const override {
    Rgba c = ctx.tf1d(intensity);
    if (ctx.sample(0, pos) > 0.5f) return {highlight_[0], highlight_[1], highlight_[2], c.a};
    c.a *= context_opacity_;
    return c;
  }

 private:
  Volume<uint8_t> selection_;
  std::array<float, 3> highlight_;
  float context_opacity_;
};

std::unique_ptr<ClassificationStrategy> make_multidim(const ParamSet& p, const ClassificationInputs& in) {
  if (!in.selection) throw usage_error("strategy multidim", "needs a selection label volume (stenomap explore writes selection.mha)");
  const auto& c = p.get_floats("highlight_color");
  if (c.size() != 3) throw usage_error("highlight_color", "expected three components r,g,b in [0,1]");
  Volume<uint8_t> labels = in.selection->like<uint8_t>();
  for (size_t i = 0; i < labels.voxels(); ++i) labels[i] = (*in.selection)[i] ? 255 : 0;
  return std::make_unique<MultidimStrategy>(labels, std::array<float, 3>{float(c[0]), float(c[1]), float(c[2])},
                                            float(p.get_float("context_opacity")));
}

STENOMAP_REGISTER_PLUGIN(
    multidim,
    (PluginInfo{PluginKind::TransferFunction, "multidim",
                "multi-dimensional TF of Chapter 4: feature-space selection in the highlight colour, the rest by the 1D TF",
                {float_list_param("highlight_color", {1.0, 0.0, 0.0}, 0.0, 1.0, "", "colour of the selected voxels"),
                 float_param("context_opacity", 1.0, 0.0, 1.0, "", "opacity factor of the unselected voxels")},
                {"selection"}}),
    TransferFunctionFactory(make_multidim));

}  // namespace
}  // namespace stenomap::texture
