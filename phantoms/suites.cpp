// Registers every suite of phantoms/suites/ as a phantom plugin: its datasets are the
// spec's, with the noise scaled and optionally only one of them generated.
#include <fmt/format.h>

#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "phantoms/embedded_suites.h"
#include "phantoms/phantom.h"
#include "phantoms/rasterizer.h"
#include "phantoms/spec.h"
#include "phantoms/suite_sources.h"

namespace stenomap::phantoms {

namespace {

// The first comment line of the spec is the suite's one-line description.
std::string first_comment(const std::string& text) {
  if (text.rfind("# ", 0) != 0) return "phantom suite";
  return text.substr(2, text.find('\n') - 2);
}

const ParamSchema kSuiteParams{
    float_param("noise_scale", 1, 0, 4, "", "multiplies every dataset's noise standard deviation"),
    string_param("only", "", "generate only the dataset of this name (empty: all)")};

[[maybe_unused]] const bool kSuitesRegistered = [] {
  for (const EmbeddedSuite& suite : embedded_suites())
    Registry::instance().add(PluginInfo{PluginKind::Phantom, suite.name, first_comment(suite.text), kSuiteParams},
                             PhantomFactory([&suite](const ParamSet& p, uint64_t seed) {
                               std::vector<PhantomDataset> out;
                               for (const PhantomSource& s : suite_sources(suite, p, seed)) out.push_back(s.generate());
                               return out;
                             }));
  return true;
}();

}  // namespace

}  // namespace stenomap::phantoms
