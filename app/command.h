#pragma once
// A CLI subcommand. Each cmd_<name>.cpp defines one and registers it with
//   STENOMAP_REGISTER_COMMAND(<name>, <order>, factory);
// where the factory adds the subcommand to the app and returns how to run it. `order`
// sorts `stenomap --help`. The CLI is a thin layer: parse options, call the
// libraries, print or write what they return.
#include <CLI/CLI.hpp>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace stenomap::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

using CommandFactory = Command (*)(CLI::App& parent);

struct CommandEntry {
  int order;
  CommandFactory factory;
};

inline std::vector<CommandEntry>& command_table() {
  static std::vector<CommandEntry> table;
  return table;
}

inline bool register_command(int order, CommandFactory f) {
  command_table().push_back({order, f});
  return true;
}

#define STENOMAP_REGISTER_COMMAND(name, order, factory) \
  [[maybe_unused]] static const bool stenomap_command_##name = ::stenomap::cli::register_command(order, factory)

// The `stenomap bench <what>` group: benchmark files add their subcommand to it.
inline CLI::App* bench_group(CLI::App& parent) {
  for (CLI::App* s : parent.get_subcommands([](CLI::App*) { return true; }))
    if (s->get_name() == "bench") return s;
  CLI::App* bench = parent.add_subcommand("bench", "Benchmarks (timings, not tests)");
  bench->require_subcommand(1);
  return bench;
}

// "NxNxN" (each >= 8) from a --size option; a usage error otherwise.
std::array<int64_t, 3> parse_volume_size(const std::string& text);
// "WxH" of an image, each in [lo, hi] pixels, from a --size option; a usage error otherwise.
std::array<int, 2> parse_image_size(const std::string& text, int lo, int hi);

// The detector `stenomap map` and the demo run unless told otherwise, and its detection
// threshold (docs/method-notes.md, "The default detector"): lumen_profile won on the
// held-out suites; `--measure stenosis_map` is the seed's method.
inline constexpr const char* kDefaultMapMeasure = "lumen_profile";

// The detection threshold a map's sidecar (<map>.json, written by `stenomap map` and
// `stenomap lesions --map`) records as T_constrict; nullopt when there is no sidecar or
// it has none. `stenomap score` and `stenomap render` classify at it unless told a level.
std::optional<double> sidecar_t_constrict(const std::string& map_path);

// Every subcommand's --help ends with an example.
inline void set_example(CLI::App* app, const std::string& example) { app->footer("Example:\n  " + example); }

// The --set key=value option shared by commands that run plugins.
inline void add_set_option(CLI::App* app, std::vector<std::string>& assignments) {
  app->add_option("--set", assignments, "Override a plugin parameter, key=value (repeatable); see `stenomap list`")
      ->type_name("KEY=VALUE");
}

}  // namespace stenomap::cli
