// stenomap bench map: the whole stenosis map (robust defaults, streaming path) on a
// generated coronary_tree phantom of the given size.
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>

#include "app/command.h"
#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "framework/util/results.h"
#include "methods/measures/measure.h"
#include "phantoms/phantom.h"

namespace stenomap::cli {

namespace {
size_t peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<size_t>(u.ru_maxrss) * 1024;
}
}  // namespace

Command bench_map_command(CLI::App& parent) {
  auto* app = bench_group(parent)->add_subcommand("map", "Time the whole stenosis map on a generated coronary_tree phantom");
  set_example(app, "stenomap bench map --size 512x512x300 --json out/bench/map.json");
  struct Opts {
    std::string size = "512x512x300", json, measure = "stenosis_map";
  };
  auto o = std::make_shared<Opts>();
  app->add_option("--size", o->size, "Volume size NxNxN")->capture_default_str();
  app->add_option("--json", o->json, "Write the figures as JSON");
  app->add_option("--measure", o->measure, "stenosis_map or lumen_profile")->capture_default_str();
  return {app, [o] {
            const auto n = parse_volume_size(o->size);
            auto data = generate_phantoms("coronary_tree", 1, {fmt::format("size={},{},{}", n[0], n[1], n[2])});
            const Volume<float>& image = data.front().image;
            const size_t rss_before = peak_rss_bytes();
            ParamSet params = Registry::instance().resolve(PluginKind::Measure, o->measure, {});
            MeasureContext ctx;
            auto t0 = std::chrono::steady_clock::now();
            Volume<float> map = make_measure(o->measure, params)->run(image, ctx);
            const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const size_t rss = peak_rss_bytes();
            nlohmann::json r{{"size", o->size}, {"voxels", image.voxels()}, {"map_s", secs}, {"peak_rss_bytes", rss},
                             {"peak_rss_before_map_bytes", rss_before}};
            fmt::print("{} of {} ({} voxels): {:.2f} s, peak RSS {:.0f} MB (before the map {:.0f} MB)\n",
                       o->measure, image.geometry().describe(), image.voxels(), secs, rss / 1e6, rss_before / 1e6);
            if (!o->json.empty()) write_result_json(o->json, r, {{"bench", "map"}, {"measure", o->measure}, {"size", o->size}, {"params", params.to_json()}});
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(bench_map, 81, bench_map_command);

}  // namespace stenomap::cli
