#include "phantoms/phantom.h"

#include <fmt/format.h>

#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/registry/registry.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"
#include "framework/util/results.h"
#include "phantoms/rasterizer.h"
#include "phantoms/spec.h"
#include "phantoms/suite_sources.h"

namespace stenomap {

std::vector<PhantomSource> list_phantoms(const std::string& name_or_spec, uint64_t seed,
                                         const std::vector<std::string>& assignments) {
  const Registry& reg = Registry::instance();
  std::vector<PhantomSource> out;
  if (const phantoms::EmbeddedSuite* suite = phantoms::find_embedded_suite(name_or_spec)) {
    return phantoms::suite_sources(*suite, reg.resolve(PluginKind::Phantom, name_or_spec, assignments), seed);
  }
  if (reg.find(PluginKind::Phantom, name_or_spec)) {  // a built-in: made now (one small dataset)
    const ParamSet params = reg.resolve(PluginKind::Phantom, name_or_spec, assignments);
    for (PhantomDataset& d : reg.factory<PhantomFactory>(PluginKind::Phantom, name_or_spec)(params, seed)) {
      auto made = std::make_shared<PhantomDataset>(std::move(d));
      out.push_back({made->name, [made] { return *made; }});
    }
    return out;
  }
  const std::string ext = full_extension(name_or_spec);
  if (ext != ".yaml" && ext != ".yml" && !path_exists(name_or_spec)) {
    const std::string hint = closest_name(name_or_spec, phantom_names());
    throw usage_error(name_or_spec, fmt::format("not a built-in phantom, a suite or a spec file{}",
                                                hint.empty() ? " (see `stenomap list phantoms`)" : fmt::format(" (did you mean '{}'?)", hint)));
  }
  if (!assignments.empty())
    throw usage_error(name_or_spec, "--set applies to built-in phantoms and suites; a spec file states its values itself");
  for (auto& scene : phantoms::load_spec(name_or_spec, seed)) {
    auto s = std::make_shared<phantoms::Scene>(std::move(scene));
    out.push_back({s->name, [s, seed] { return phantoms::rasterize_scene(*s, seed); }});
  }
  return out;
}

std::vector<PhantomDataset> generate_phantoms(const std::string& name_or_spec, uint64_t seed,
                                              const std::vector<std::string>& assignments) {
  std::vector<PhantomDataset> out;
  for (const PhantomSource& s : list_phantoms(name_or_spec, seed, assignments)) out.push_back(s.generate());
  return out;
}

std::vector<std::string> phantom_names() { return Registry::instance().names(PluginKind::Phantom); }

void write_phantom(const PhantomDataset& d, const std::string& dir) {
  ensure_directory(dir);
  const std::string base = (std::filesystem::path(dir) / d.name).string();
  write_volume(d.image, base + ".mha");
  write_volume(d.truth, base + ".truth.mha");
  write_volume(d.vessel, base + ".vessel.mha");
  write_volume(d.segments, base + ".segments.mha");
  write_json(base + ".json", d.meta);
}

}  // namespace stenomap
