#include "framework/render/classification.h"

#include "framework/registry/registry.h"

namespace stenomap::render {

std::unique_ptr<ClassificationStrategy> make_strategy(const std::string& name, const std::vector<std::string>& assignments,
                                                      const ClassificationInputs& inputs) {
  const auto& registry = Registry::instance();
  ParamSet params = registry.resolve(PluginKind::TransferFunction, name, assignments);
  return registry.factory<TransferFunctionFactory>(PluginKind::TransferFunction, name)(params, inputs);
}

}  // namespace stenomap::render
