#include "methods/measures/measure.h"

#include "framework/registry/registry.h"

namespace stenomap {

std::unique_ptr<Measure> make_measure(const std::string& name, const ParamSet& params) {
  return Registry::instance().factory<MeasureFactory>(PluginKind::Measure, name)(params);
}

}  // namespace stenomap
