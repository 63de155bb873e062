// stenomap view <volume>: the interactive explorer (docs/viewer.md).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "app/command.h"
#include "framework/render/number_list.h"
#include "framework/render/paraview_preset.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "viewer/viewer_app.h"

namespace stenomap::cli {
namespace {

struct ViewOptions {
  std::string volume, map, features, lesions, state, tf, strategy, camera, size, backend, script, screenshot;
  std::string save_state = "view_state.yaml";
  std::vector<std::string> assignments;
  int preview_scale = 4;
};

std::string absolute(const std::string& path) { return std::filesystem::absolute(path).lexically_normal().string(); }

int run_view(const ViewOptions& o) {
  viewer::require_display();  // before anything is read: fail fast, with one line
  viewer::ViewState state;
  if (!o.state.empty()) state = viewer::load_view_state(o.state);
  else if (o.volume.empty()) throw usage_error("stenomap view", "expected a volume (or --state state.yaml)");
  if (!o.volume.empty()) state.panel.volume = absolute(o.volume);
  if (!o.map.empty()) state.panel.map = absolute(o.map);
  if (!o.features.empty()) state.features = absolute(o.features);
  if (!o.lesions.empty()) state.lesions = absolute(o.lesions);
  if (!o.tf.empty()) state.panel.tf = render::read_paraview_preset(o.tf);
  if (!o.backend.empty()) state.backend = render::to_string(render::parse_backend(o.backend));
  if (!o.size.empty()) {
    const auto size = parse_image_size(o.size, 64, 2048);
    state.panel.view.width = size[0];
    state.panel.view.height = size[1];
  }
  if (!o.camera.empty()) {
    render::Camera c = render::Camera::parse(o.camera, "--camera");
    state.panel.view.camera.azimuth_deg = c.azimuth_deg;
    state.panel.view.camera.elevation_deg = c.elevation_deg;
    state.panel.view.camera.zoom = c.zoom;
  }
  if (!o.strategy.empty()) {
    if (o.strategy != state.panel.strategy) state.panel.set.clear();  // the parameters of another strategy
    state.panel.strategy = o.strategy;
  } else if (o.state.empty()) {
    state.panel.strategy = !state.panel.map.empty() ? "stenosis" : !state.features.empty() ? "multidim" : "tf1d";
  }
  for (const auto& a : o.assignments) {
    auto eq = a.find('=');
    if (eq == std::string::npos) throw usage_error("--set", fmt::format("expected key=value, found '{}'", a));
    state.panel.set.emplace_back(a.substr(0, eq), a.substr(eq + 1));
  }
  // A new map classifies at its detector's level (its .json sidecar), as `stenomap render`
  // and `stenomap score` do, unless --set gives one.
  if (!o.map.empty() && state.panel.strategy == "stenosis" &&
      std::none_of(state.panel.set.begin(), state.panel.set.end(), [](const auto& kv) { return kv.first == "t_constrict"; }))
    if (const auto t = sidecar_t_constrict(o.map)) state.panel.set.emplace_back("t_constrict", fmt::format("{}", *t));

  viewer::ViewerOptions options;
  options.backend = render::parse_backend(state.backend);
  options.preview_scale = o.preview_scale;
  if (!o.script.empty()) options.script = viewer::load_script(o.script);
  if (!o.screenshot.empty() && full_extension(o.screenshot) != ".png")
    throw usage_error("--screenshot", fmt::format("expected a file ending in .png, found '{}'", o.screenshot));
  options.screenshot = o.screenshot;
  options.state_path = o.save_state;
  viewer::ViewerSession session(state);
  return viewer::run_viewer(session, options);
}

}  // namespace

Command view_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("view", "Interactive explorer: 3D view, slices with ROI cube, parallel coordinates, TF editor");
  set_example(app, "stenomap view ct.mha --map map.mha --tf experiments/tf/ccta_coronary.json");
  auto o = std::make_shared<ViewOptions>();
  app->add_option("volume", o->volume, "Intensity volume (HU); optional with --state");
  app->add_option("--map", o->map, "Stenosis map ([0,1] float or the 8-bit map)");
  app->add_option("--features", o->features, "Feature table (.sft from `stenomap explore`) for the parallel coordinates");
  app->add_option("--lesions", o->lesions, "lesions.json of `stenomap lesions`: the lesion table (a click on a row moves the crosshair to the lesion and faces the 3D camera to it)");
  app->add_option("--state", o->state, "Open a saved state (the YAML that `save state` writes)");
  app->add_option("--tf", o->tf, "1-D TF as a ParaView JSON preset (default: a ramp over the upper intensities)");
  app->add_option("--strategy", o->strategy, "Classification strategy (default: stenosis with --map, multidim with --features, else tf1d)");
  add_set_option(app, o->assignments);
  app->add_option("--camera", o->camera, "Azimuth, elevation (degrees) and zoom")->type_name("AZ,EL,ZOOM");
  app->add_option("--size", o->size, "Size of the 3D pane (default 512x512)")->type_name("WxH");
  app->add_option("--backend", o->backend, "gl (OpenGL 4.5, headless EGL) or cpu: the ray caster of `stenomap render`");
  app->add_option("--preview-scale", o->preview_scale, "While dragging, render at 1/N of the resolution")
      ->capture_default_str()->check(CLI::Range(1, 16));
  app->add_option("--script", o->script, "Replay scripted input (docs/viewer.md), then exit");
  app->add_option("--screenshot", o->screenshot, "Write the window as a PNG once the 3D view is final, then exit");
  app->add_option("--save-state", o->save_state, "File of the `save state` button")->capture_default_str();
  return {app, [o] { return run_view(*o); }};
}

STENOMAP_REGISTER_COMMAND(view, 55, view_command);

}  // namespace stenomap::cli
