// tf1d: conventional classification, eq. (3.11): c = TF_c(f), alpha = TF_alpha(f).
#include "framework/registry/registry.h"
#include "framework/render/classification.h"

namespace stenomap::tf {
namespace {

using namespace stenomap::render;

class Tf1dStrategy : public ClassificationStrategy {
 public:
  std::string glsl() const override { return "vec4 classify(float intensity, vec3 pos) { return tf1d(intensity); }\n"; }
  Rgba classify(float intensity, const Vec3&, const SampleContext& ctx) const override { return ctx.tf1d(intensity); }
};

STENOMAP_REGISTER_PLUGIN(tf1d,
                         (PluginInfo{PluginKind::TransferFunction, "tf1d",
                                     "conventional 1-D transfer function, eq. (3.11)", {}}),
                         TransferFunctionFactory([](const ParamSet&, const ClassificationInputs&) {
                           return std::unique_ptr<ClassificationStrategy>(new Tf1dStrategy);
                         }));

}  // namespace
}  // namespace stenomap::tf
