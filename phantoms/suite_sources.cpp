#include "phantoms/suite_sources.h"

#include <fmt/format.h>

#include <memory>

#include "framework/util/error.h"
#include "phantoms/rasterizer.h"
#include "phantoms/spec.h"

namespace stenomap::phantoms {

const EmbeddedSuite* find_embedded_suite(const std::string& name) {
  for (const EmbeddedSuite& suite : embedded_suites())
    if (suite.name == name) return &suite;
  return nullptr;
}

std::vector<PhantomSource> suite_sources(const EmbeddedSuite& suite, const ParamSet& p, uint64_t seed) {
  std::vector<Scene> scenes = parse_spec(suite.text, suite.file, seed);
  const std::string& only = p.get_string("only");
  std::vector<PhantomSource> out;
  for (Scene& s : scenes) {
    if (!only.empty() && s.name != only) continue;
    s.imaging.noise_hu *= p.get_float("noise_scale");
    auto scene = std::make_shared<Scene>(std::move(s));
    out.push_back({scene->name, [scene, seed] { return rasterize_scene(*scene, seed); }});
  }
  if (out.empty()) {
    std::vector<std::string> names;
    for (const auto& s : scenes) names.push_back(s.name);
    throw usage_error("--set only", fmt::format("suite {} has no dataset '{}' (it has {})", suite.name, only, fmt::join(names, ", ")));
  }
  return out;
}

}  // namespace stenomap::phantoms
