// stenomap explore [volume] --config explore.yaml -o dir: Chapter 4's parallel-coordinates
// exploration with the multi-dimensional TF (methods/texture/exploration.h).
#include <fmt/format.h>

#include "app/command.h"
#include "framework/io/image_io.h"
#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "methods/texture/exploration.h"
#include "phantoms/phantom.h"

namespace stenomap::cli {

namespace {

struct ExploreArgs {
  std::string volume, config, out, truth;
  bool csv = false;
};

// The volume (and its truth) from a file, or from the config's built-in phantom.
texture::ExploreInput load_input(const ExploreArgs& a, const texture::ExploreConfig& c) {
  texture::ExploreInput in;
  if (!a.volume.empty()) {
    in.source = a.volume;
    in.image = read_volume<float>(a.volume);
  } else {
    if (c.phantom.empty())
      throw usage_error("explore", "give a volume or 'dataset: {phantom: <name>}' in " + a.config);
    const auto& registry = Registry::instance();
    ParamSet params = registry.resolve(PluginKind::Phantom, c.phantom, {});
    auto datasets = registry.factory<PhantomFactory>(PluginKind::Phantom, c.phantom)(params, uint64_t(c.seed));
    if (datasets.empty()) throw runtime_error("phantom " + c.phantom, "generated no dataset");
    in.source = "phantom:" + c.phantom;
    in.image = datasets.front().image;
    in.truth = datasets.front().truth;
  }
  if (!a.truth.empty()) in.truth = read_volume<uint8_t>(a.truth);
  return in;
}

int run_explore(const ExploreArgs& a) {
  texture::ExploreConfig config = texture::load_explore_config(a.config);
  config.write_csv = a.csv;
  texture::ExploreInput input = load_input(a, config);
  nlohmann::json s = texture::run_exploration(input, config, a.out);
  fmt::print("{}: {} voxels analysed, {} selected\n", input.source, s["feature_voxels"].get<size_t>(),
             s["selected_voxels"].get<size_t>());
  if (s.contains("dice"))
    fmt::print("Dice against the truth: selection {:.3f}, 1D TF alone {:.3f}\n", s["dice"].get<double>(),
               s["dice_tf1d"].get<double>());
  fmt::print("wrote {}/{{pcp.png, selection.mha, mpr.png, render.png, summary.json}}\n", a.out);
  return 0;
}

}  // namespace

Command explore_command(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "explore", "Parallel-coordinates exploration of statistical and texture features (Chapter 4): ROI, brush or k-means");
  set_example(app, "stenomap explore --config experiments/explore/brain_tumor_kmeans.yaml -o out/explore");
  auto a = std::make_shared<ExploreArgs>();
  app->add_option("volume", a->volume, "Image file (default: the config's dataset phantom)");
  app->add_option("--config", a->config, "Explore config YAML (schema: methods/texture/explore_config.h)")->required();
  app->add_option("-o,--output", a->out, "Output folder")->required();
  app->add_option("--truth", a->truth, "Label volume of the region to find (non-zero); adds Dice to summary.json");
  app->add_flag("--csv", a->csv, "Also write the feature table as features.csv (voxel, x, y, z, features)");
  return {app, [a] { return run_explore(*a); }};
}

STENOMAP_REGISTER_COMMAND(explore, 61, explore_command);

}  // namespace stenomap::cli
