// stenomap demo -o <dir>: the main job end to end on built-in phantoms — generate them,
// sweep the default stenosis map over detection thresholds and score it, render the
// qualitative figures, and write the report.
#include <fmt/format.h>

#include <filesystem>

#include "app/command.h"
#include "app/sweep_backend.h"
#include "framework/config/experiment.h"
#include "framework/io/image_io.h"
#include "framework/registry/registry.h"
#include "framework/render/egl_context.h"
#include "framework/render/figure.h"
#include "framework/util/atomic_file.h"
#include "framework/util/conventions.h"
#include "framework/util/error.h"
#include "methods/measures/measure.h"
#include "phantoms/phantom.h"
#include "framework/render/paraview_preset.h"
#include "reports/report.h"
#include "viewer/viewer_session.h"

namespace fs = std::filesystem;

namespace stenomap::cli {

namespace {

// The figure data: the phantoms and their maps, as `stenomap phantom` and `stenomap map` write them.
void write_figure_data(const std::string& dir) {
  ensure_directory(dir);
  ParamSet params = Registry::instance().resolve(PluginKind::Measure, kDefaultMapMeasure, {});
  for (const char* name : {"three_stenoses", "coronary_tree"}) {
    for (auto& d : generate_phantoms(name, 1)) {
      write_phantom(d, dir);
      MeasureContext ctx;
      write_volume(quantize_unit_interval(make_measure(kDefaultMapMeasure, params)->run(d.image, ctx)),
                   (fs::path(dir) / (d.name + ".map.mha")).string());
    }
  }
}

// The default detector's T_constrict (its declared default).
double params_t_constrict() {
  const ParamSet p = Registry::instance().resolve(PluginKind::Measure, kDefaultMapMeasure, {});
  return p.has("T_constrict") ? p.get_float("T_constrict") : kDefaultTConstrict;
}

// A state of `stenomap view` on the coronary tree with its map (stenosis-based
// classification, delta = 0.4), written without a window, to open with --state.
std::string write_view_state(const std::string& data, const std::string& tf, const std::string& path) {
  viewer::ViewState st;
  st.title = "coronary_tree, delta 0.4 (view state)";
  st.panel.volume = fs::absolute(fs::path(data) / "coronary_tree.mha").string();
  st.panel.map = fs::absolute(fs::path(data) / "coronary_tree.map.mha").string();
  st.panel.tf = render::read_paraview_preset(tf);
  st.panel.strategy = "stenosis";
  st.panel.set = {{"delta", "0.4"}, {"t_constrict", fmt::format("{:g}", params_t_constrict())}};
  st.panel.view.camera.azimuth_deg = 30;
  st.panel.view.camera.elevation_deg = 20;
  st.panel.view.width = st.panel.view.height = 384;
  viewer::ViewerSession session(st);
  session.save(path);
  return path;
}

}  // namespace

Command demo_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("demo", "Run the main job on built-in phantoms and write a report (make demo)");
  set_example(app, "stenomap demo -o out/demo");
  struct Opts {
    std::string dir = "out/demo", experiment = "experiments/demo.yaml", figures = "experiments/figures";
  };
  auto o = std::make_shared<Opts>();
  app->add_option("-o,--output", o->dir, "Output folder (replaced)")->capture_default_str();
  app->add_option("--experiment", o->experiment, "The demo experiment")->capture_default_str();
  app->add_option("--figures", o->figures, "Folder of figure YAMLs to render ('' for none)")->capture_default_str();
  return {app, [o] {
            Experiment ex = load_experiment(o->experiment);
            fs::remove_all(o->dir);
            SweepSummary s = run_experiment(ex, SweepOptions{o->dir, false, {}, false});
            fmt::print("sweep: {} rows over {} datasets x {} points, {} Hessian computations, {:.1f} s\n", s.rows, s.datasets,
                       s.points, s.hessian_computations, s.wall_s);
            if (!o->figures.empty() && fs::is_directory(o->figures)) {
              const std::string data = (fs::path(o->dir) / "data").string(), figs = (fs::path(o->dir) / "figures").string();
              write_figure_data(data);
              std::vector<fs::path> yamls;
              for (const auto& e : fs::directory_iterator(o->figures))
                if (e.path().extension() == ".yaml") yamls.push_back(e.path());
              std::sort(yamls.begin(), yamls.end());
              fs::path figures = fs::path(o->figures);
              if (!figures.has_filename()) figures = figures.parent_path();  // "experiments/figures/"
              const fs::path tf = figures.parent_path() / "tf" / "ccta_coronary.json";
              if (fs::exists(tf)) {
                yamls.push_back(write_view_state(data, tf.string(), (fs::path(o->dir) / "view_state.yaml").string()));
                fmt::print("view state: {} (open it with `stenomap view --state {}`)\n", yamls.back().string(), yamls.back().string());
              } else {
                fmt::print("view state: skipped, no TF preset {}\n", tf.string());
              }
              for (const auto& y : yamls) {
                render::FigureRun run;
                run.data_dir = data;
                try {
                  fmt::print("figure: {}\n", render::render_figure(y.string(), figs, run));
                } catch (const Error& e) {
                  // Only a missing GL/EGL falls back to the CPU ray caster; a YAML or data
                  // error surfaces.
                  if (e.subject() != render::kGlUnavailable) throw;
                  run.backend = render::Backend::Cpu;
                  fmt::print("figure: {} (CPU backend: {})\n", render::render_figure(y.string(), figs, run), e.reason());
                }
              }
            }
            write_report(o->dir);
            fmt::print("{}\n", (fs::path(o->dir) / "report.html").string());
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(demo, 90, demo_command);

}  // namespace stenomap::cli
