// stenomap bench map: the whole stenosis map (robust defaults, streaming path) on a
// generated coronary_tree phantom of the given size. With --backend gl the map is made
// on the CPU and with the GL engine in the same run: both times, their ratio, the GL
// renderer and the largest difference between the two maps.
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>

#include "app/backend_option.h"
#include "app/command.h"
#include "framework/render/gl_compute.h"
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
    std::string size = "512x512x300", json, measure = "stenosis_map", backend = "cpu";
  };
  auto o = std::make_shared<Opts>();
  app->add_option("--size", o->size, "Volume size NxNxN")->capture_default_str();
  app->add_option("--json", o->json, "Write the figures as JSON");
  app->add_option("--measure", o->measure, "stenosis_map or lumen_profile")->capture_default_str();
  app->add_option("--backend", o->backend, "cpu, or gl: the GL engine timed against the CPU in the same run")
      ->capture_default_str()
      ->check(CLI::IsMember({"cpu", "gl"}));
  return {app, [o] {
            const auto n = parse_volume_size(o->size);
            auto data = generate_phantoms("coronary_tree", 1, {fmt::format("size={},{},{}", n[0], n[1], n[2])});
            const Volume<float>& image = data.front().image;
            const size_t rss_before = peak_rss_bytes();
            ParamSet params = Registry::instance().resolve(PluginKind::Measure, o->measure, {});
            auto timed = [&](ComputeBackend backend, Volume<float>& map) {
              MeasureContext ctx;
              ctx.backend = backend;
              auto t0 = std::chrono::steady_clock::now();
              map = make_measure(o->measure, params)->run(image, ctx);
              return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            };
            Volume<float> map;
            const double secs = timed(ComputeBackend::Cpu, map);
            const size_t rss = peak_rss_bytes();
            nlohmann::json r{{"size", o->size}, {"voxels", image.voxels()}, {"map_s", secs}, {"peak_rss_bytes", rss},
                             {"peak_rss_before_map_bytes", rss_before}};
            fmt::print("{} of {} ({} voxels): {:.2f} s, peak RSS {:.0f} MB (before the map {:.0f} MB)\n",
                       o->measure, image.geometry().describe(), image.voxels(), secs, rss / 1e6, rss_before / 1e6);
            if (o->backend == "gl") {
              // The context and the shaders are made before the clock starts.
              render::GlCompute& gl = render::GlCompute::shared();
              std::string renderer;
              {
                auto held = gl.lock();
                renderer = gl.renderer();
              }
              Geometry small = image.geometry();
              small.size = {24, 24, 24};
              MeasureContext warm;
              warm.backend = ComputeBackend::Gl;
              make_measure(o->measure, params)->run(Volume<float>(small, -100.f), warm);  // compiles the shaders
              Volume<float> gl_map;
              const double gl_secs = timed(ComputeBackend::Gl, gl_map);
              double diff = 0;
              for (size_t i = 0; i < map.voxels(); ++i) diff = std::max(diff, double(std::abs(map[i] - gl_map[i])));
              r["gl_map_s"] = gl_secs;
              r["cpu_over_gl"] = secs / gl_secs;
              r["gl_renderer"] = renderer;
              r["max_abs_difference"] = diff;
              fmt::print("{} with the GL engine ({}): {:.2f} s, CPU / GL = {:.2f}, largest map difference {:.2g}\n", o->measure,
                         renderer, gl_secs, secs / gl_secs, diff);
            }
            if (!o->json.empty()) write_result_json(o->json, r, {{"bench", "map"}, {"measure", o->measure}, {"size", o->size}, {"backend", o->backend}, {"params", params.to_json()}});
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(bench_map, 81, bench_map_command);

}  // namespace stenomap::cli
