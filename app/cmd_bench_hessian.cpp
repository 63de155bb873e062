// stenomap bench hessian: our Hessian + eigenvalues against ITK's on the same volume,
// with the same thread count, in one run (ratios, not absolute times, are the result).
#include <fmt/format.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "app/command.h"
#include "framework/util/error.h"
#include "framework/util/results.h"
#include "methods/hessian/hessian_eigen.h"
#include "methods/hessian/itk_reference.h"

namespace stenomap::cli {

namespace {

// Tubes in a noisy background, CT-like values (HU), deterministic.
Volume<float> bench_volume(const std::array<int64_t, 3>& size) {
  Geometry g;
  g.size = size;
  g.spacing = {0.35, 0.35, 0.45};
  Volume<float> v(g);
  std::mt19937_64 rng(1);
  std::normal_distribution<float> noise(0.f, 25.f);
  for (int64_t z = 0; z < size[2]; ++z)
    for (int64_t y = 0; y < size[1]; ++y)
      for (int64_t x = 0; x < size[0]; ++x) {
        double d = std::hypot(double(y % 64) - 32.0, double(x % 64) - 32.0 - 0.2 * double(z % 64));
        v(x, y, z) = (d < 5.0 ? 400.f : -80.f) + noise(rng);
      }
  return v;
}

template <class F>
double seconds(F f) {
  auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Command bench_hessian_command(CLI::App& parent) {
  auto* app = bench_group(parent)->add_subcommand("hessian", "Time our Hessian + eigenvalues against ITK's (same volume, same threads)");
  set_example(app, "stenomap bench hessian --size 256x256x128 --sigma 0.875 --json out/bench/hessian.json");
  struct Opts {
    std::string size = "256x256x128", json;
    double sigma = 0.875;
    int threads = 2, window = 13, repeat = 3;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("--size", o->size, "Volume size NxNxN")->capture_default_str();
  app->add_option("--sigma", o->sigma, "Gaussian scale in mm")->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--window", o->window, "Our kernel window (voxels, odd)")->capture_default_str();
  app->add_option("--bench-threads", o->threads, "Threads for both")->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--repeat", o->repeat, "Runs of each; the median is reported")->capture_default_str()->check(CLI::Range(1, 20));
  app->add_option("--json", o->json, "Write the figures as JSON");
  return {app, [o] {
            Volume<float> v = bench_volume(parse_volume_size(o->size));
            HessianOptions h;
            h.sigma_mm = o->sigma;
            h.window = o->window;
            // Alternate the two so that machine load drifts affect both alike; medians.
            std::vector<double> ours_runs, itk_runs;
            tbb::task_arena arena(o->threads);
            for (int i = 0; i < o->repeat; ++i) {
              arena.execute([&] { ours_runs.push_back(seconds([&] { compute_eigen_fields(v, h); })); });
              itk_runs.push_back(seconds([&] { itk_eigen_fields(v, o->sigma, o->threads); }));
            }
            auto median = [](std::vector<double> x) {
              std::sort(x.begin(), x.end());
              return x[x.size() / 2];
            };
            const double ours = median(ours_runs), itk = median(itk_runs);
            const double mvox = static_cast<double>(v.voxels()) / 1e6;
            nlohmann::json r{{"size", o->size}, {"sigma_mm", o->sigma}, {"window", o->window}, {"threads", o->threads}, {"repeat", o->repeat}, {"ours_runs_s", ours_runs}, {"itk_runs_s", itk_runs},
                             {"ours_s", ours}, {"itk_s", itk}, {"ratio", itk / ours},
                             {"ours_mvoxel_per_s", mvox / ours}, {"itk_mvoxel_per_s", mvox / itk}};
            fmt::print("ours {:.3f} s ({:.1f} Mvoxel/s), ITK {:.3f} s ({:.1f} Mvoxel/s), ratio itk/ours {:.2f}\n", ours,
                       mvox / ours, itk, mvox / itk, itk / ours);
            if (!o->json.empty()) write_result_json(o->json, r, {{"bench", "hessian"}, {"size", o->size}});
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(bench_hessian, 80, bench_hessian_command);

}  // namespace stenomap::cli
