#include "phantoms/phantom.h"

#include <fmt/format.h>

#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/registry/registry.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/results.h"
#include "phantoms/rasterizer.h"
#include "phantoms/spec.h"

namespace stenomap {

std::vector<PhantomDataset> generate_phantoms(const std::string& name_or_spec, uint64_t seed,
                                              const std::vector<std::string>& assignments) {
  const Registry& reg = Registry::instance();
  if (reg.find(PluginKind::Phantom, name_or_spec)) {
    const ParamSet params = reg.resolve(PluginKind::Phantom, name_or_spec, assignments);
    return reg.factory<PhantomFactory>(PluginKind::Phantom, name_or_spec)(params, seed);
  }
  const std::string ext = full_extension(name_or_spec);
  if (ext != ".yaml" && ext != ".yml" && !std::filesystem::exists(name_or_spec)) {
    const std::string hint = closest_name(name_or_spec, phantom_names());
    throw usage_error(name_or_spec, fmt::format("not a built-in phantom, a suite or a spec file{}",
                                                hint.empty() ? " (see `stenomap list phantoms`)" : fmt::format(" (did you mean '{}'?)", hint)));
  }
  if (!assignments.empty())
    throw usage_error(name_or_spec, "--set applies to built-in phantoms and suites; a spec file states its values itself");
  std::vector<PhantomDataset> out;
  for (const auto& scene : phantoms::load_spec(name_or_spec, seed)) out.push_back(phantoms::rasterize_scene(scene, seed));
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
