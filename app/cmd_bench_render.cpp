// stenomap bench render: ms per frame of both ray casters on the same volume and view.
#include <fmt/format.h>

#include <chrono>

#include "app/command.h"
#include "framework/render/paraview_preset.h"
#include "framework/render/renderer.h"
#include "framework/render/scene_inputs.h"
#include "framework/render/tube_scene.h"

namespace stenomap::cli {

namespace {

struct BenchOptions {
  std::string volume, map, tf, strategy = "stenosis";  // tf1d when there is no map
  int n = 128, frames = 3;
  int width = 512, height = 512;
};

// A preset for the synthetic tubes when no --tf is given: transparent fat, opaque lumen.
render::TransferFunction1D tube_tf() {
  render::TransferFunction1D tf;
  tf.name = "bench";
  tf.colors = {{150, 0.8f, 0.1f, 0.1f}, {400, 1.0f, 0.9f, 0.85f}};
  tf.opacity = {{150, 0.0f}, {300, 0.6f}};
  return tf;
}

int run_bench(const BenchOptions& o) {
  using namespace render;
  RenderScene scene;
  ClassificationInputs inputs;
  if (o.volume.empty()) {
    TubeScene tubes = three_tube_scene(o.n);
    scene.intensity = tubes.intensity;
    inputs.stenosis_map = tubes.map;
  } else {
    scene.intensity = read_intensity(o.volume);
    if (!o.map.empty()) inputs.stenosis_map = read_unit_map(o.map, scene.intensity.geometry());
  }
  scene.tf = o.tf.empty() ? tube_tf() : read_paraview_preset(o.tf);
  const std::string strategy = inputs.stenosis_map ? o.strategy : "tf1d";
  scene.strategy = make_strategy(strategy, strategy == "stenosis" ? std::vector<std::string>{"delta=0.5"} : std::vector<std::string>{}, inputs);
  ViewSettings view;
  view.width = o.width;
  view.height = o.height;
  view.camera.elevation_deg = 20;
  fmt::print("volume {}, {}x{} image, strategy {}, {} frames after one warm-up\n", scene.intensity.geometry().describe(),
             view.width, view.height, strategy, o.frames);
  for (Backend b : {Backend::Gl, Backend::Cpu}) {
    auto renderer = make_renderer(b);
    renderer->load(scene);
    renderer->render(view);
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < o.frames; ++i) renderer->render(view);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / o.frames;
    fmt::print("{:<4} {:9.1f} ms/frame {:8.2f} fps  ({})\n", to_string(b), ms, 1000.0 / ms, renderer->describe());
  }
  return 0;
}

}  // namespace

Command bench_render_command(CLI::App& parent) {
  auto* app = bench_group(parent)->add_subcommand("render", "ms per frame of the GL and CPU ray casters on the same volume and view");
  set_example(app, "stenomap bench render --n 128 --frames 3");
  auto o = std::make_shared<BenchOptions>();
  app->add_option("--volume", o->volume, "Intensity volume (default: the synthetic three-tube scene)");
  app->add_option("--map", o->map, "Stenosis map for --volume");
  app->add_option("--strategy", o->strategy, "Strategy when there is a map (delta = 0.5 for stenosis)")->capture_default_str();
  app->add_option("--tf", o->tf, "ParaView preset (default: one for the synthetic tubes)");
  app->add_option("--n", o->n, "Size of the synthetic cube, voxels")->capture_default_str()->check(CLI::Range(16, 512));
  app->add_option("--frames", o->frames, "Timed frames per backend")->capture_default_str()->check(CLI::Range(1, 1000));
  app->add_option("--width", o->width, "Image width")->capture_default_str()->check(CLI::Range(8, 8192));
  app->add_option("--height", o->height, "Image height")->capture_default_str()->check(CLI::Range(8, 8192));
  return {app, [o] { return run_bench(*o); }};
}

STENOMAP_REGISTER_COMMAND(bench_render, 80, bench_render_command);

}  // namespace stenomap::cli
