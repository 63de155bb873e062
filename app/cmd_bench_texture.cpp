// stenomap bench texture: time of the Chapter 4 feature fields (adaptive growing and
// adaptive-block GLCM) on a synthetic cube where a 1D TF selects about 10 % of the voxels.
#include <fmt/format.h>

#include <chrono>
#include <random>

#include "app/command.h"
#include "methods/texture/features.h"

namespace stenomap::cli {

namespace {

struct TextureBenchOptions {
  int n = 256, r_max = 6, bins = 16;
  std::string aggregation = "merged";
};

// A ball of tissue (mean 100, noise 10) holding a rougher ball (noise 25) in air (0,
// noise 10), 1 mm voxels. Its radius makes the ball 10 % of the cube.
Volume<float> bench_volume(int n, Volume<uint8_t>& mask) {
  Geometry g;
  g.size = {n, n, n};
  Volume<float> v(g);
  mask = v.like<uint8_t>();
  const double outer = n * std::cbrt(0.1 * 3 / (4 * 3.14159265358979)), inner = 0.4 * outer, c = (n - 1) / 2.0;
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        double r = std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c));
        float value = r < inner ? 100 + 25 * noise(rng) : r < outer ? 100 + 10 * noise(rng) : 10 * noise(rng);
        v(x, y, z) = value;
        mask(x, y, z) = value > 40 && value < 160;  // the 1D TF's opacity > 0
      }
  return v;
}

int run_texture_bench(const TextureBenchOptions& o) {
  Volume<uint8_t> mask;
  Volume<float> image = bench_volume(o.n, mask);
  texture::FeatureOptions f;
  f.growing.r_max = o.r_max;
  f.discretisation.bins = o.bins;
  f.aggregation = texture::aggregation_from_string(o.aggregation);
  texture::FeatureTimings t;
  auto start = std::chrono::steady_clock::now();
  texture::FeatureTable table = texture::compute_features(image, mask, f, &t);
  double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<size_t> histogram(o.r_max + 1, 0);
  for (float r : table.column("radius")) ++histogram[size_t(r)];
  fmt::print("volume {}^3, {} voxels selected ({:.1f} %), r_max {}, {} bins, {} aggregation\n", o.n, table.rows(),
             100.0 * table.rows() / image.voxels(), o.r_max, o.bins, o.aggregation);
  fmt::print("radius histogram r=1..{}: {}\n", o.r_max,
             fmt::join(std::vector<size_t>(histogram.begin() + 1, histogram.end()), " "));
  fmt::print("growing {:.2f} s ({:.0f} %), discretisation {:.2f} s, GLCM {:.2f} s ({:.0f} %), total {:.2f} s\n",
             t.growing_s, 100 * t.growing_s / total, t.discretisation_s, t.glcm_s, 100 * t.glcm_s / total, total);
  return 0;
}

}  // namespace

Command bench_texture_command(CLI::App& parent) {
  auto* app = bench_group(parent)->add_subcommand(
      "texture", "Time adaptive growing and adaptive-block GLCM features on a cube with a 10 % 1D-TF selection");
  set_example(app, "stenomap --threads 2 bench texture --n 256");
  auto o = std::make_shared<TextureBenchOptions>();
  app->add_option("--n", o->n, "Cube size, voxels")->capture_default_str()->check(CLI::Range(16, 1024));
  app->add_option("--r-max", o->r_max, "Largest sphere radius, voxels")->capture_default_str()->check(CLI::Range(1, 32));
  app->add_option("--bins", o->bins, "Grey levels (fixed bin number)")->capture_default_str()->check(CLI::Range(2, 256));
  app->add_option("--aggregation", o->aggregation, "merged or averaged")
      ->check(CLI::IsMember({"averaged", "merged"}))
      ->capture_default_str();
  return {app, [o] { return run_texture_bench(*o); }};
}

STENOMAP_REGISTER_COMMAND(bench_texture, 96, bench_texture_command);

}  // namespace stenomap::cli
