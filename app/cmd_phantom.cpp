// stenomap phantom <spec.yaml | name> -o <dir>: synthetic CCTA-like phantoms with
// ground truth (phantoms/phantom.h). --bench times the generation instead.
#include <fmt/format.h>

#include <chrono>

#include "app/command.h"
#include "framework/util/error.h"
#include "phantoms/phantom.h"

namespace stenomap::cli {

namespace {

std::string summary(const PhantomDataset& d) {
  int significant = 0;
  for (const auto& s : d.meta.value("stenoses", nlohmann::json::array())) significant += s.value("label", 0) > 0;
  return fmt::format("{} ({}, {} stenoses, {} significant)", d.name, d.image.geometry().describe(),
                     d.meta.value("stenoses", nlohmann::json::array()).size(), significant);
}

}  // namespace

Command phantom_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("phantom", "Generate synthetic CCTA-like phantoms with ground truth (built-in, suite or spec YAML)");
  set_example(app, "stenomap phantom three_stenoses -o out/ --set noise_hu=20 --seed 3\n"
                   "  stenomap phantom eval10 -o data/eval10\n"
                   "  stenomap phantom my_spec.yaml -o out/\n"
                   "  stenomap phantom coronary_tree --set size=512,512,300 --bench");
  auto source = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto seed = std::make_shared<uint64_t>(1);
  auto sets = std::make_shared<std::vector<std::string>>();
  auto bench = std::make_shared<bool>(false);
  app->add_option("phantom", *source, "A built-in phantom or suite (`stenomap list phantoms`) or a spec YAML file")->required();
  app->add_option("-o,--output", *out, "Output folder (created); each dataset writes <name>.mha, .truth.mha, .vessel.mha, "
                                       ".segments.mha and .json");
  app->add_option("--seed", *seed, "Seed of the noise and the tortuosity (default 1)");
  add_set_option(app, *sets);
  app->add_flag("--bench", *bench, "Time the generation and print it; writes only when -o is given");
  return {app, [=] {
            if (out->empty() && !*bench) throw usage_error("phantom", "give an output folder with -o (or --bench to only time it)");
            const auto start = std::chrono::steady_clock::now();
            const std::vector<PhantomDataset> datasets = generate_phantoms(*source, *seed, *sets);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            for (const auto& d : datasets) {
              if (!out->empty()) write_phantom(d, *out);
              fmt::print("{} {}\n", out->empty() ? "generated" : "wrote", summary(d));
            }
            if (*bench) {
              size_t voxels = 0;
              for (const auto& d : datasets) voxels += d.image.voxels();
              fmt::print("bench: {} dataset(s), {} voxels, generated in {:.2f} s ({:.1f} Mvoxel/s)\n", datasets.size(), voxels,
                         seconds, voxels / seconds / 1e6);
            }
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(phantom, 30, phantom_command);

}  // namespace stenomap::cli
