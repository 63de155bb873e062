// stenomap render <volume>: one ray-cast image with a 1-D TF and a classification strategy.
#include <fmt/format.h>

#include <algorithm>

#include "app/command.h"
#include "framework/render/number_list.h"
#include "framework/render/paraview_preset.h"
#include "framework/render/renderer.h"
#include "framework/render/scene_inputs.h"
#include "framework/io/image_io.h"
#include "framework/registry/registry.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"

namespace stenomap::cli {

namespace {

struct RenderOptions {
  std::string volume, map, selection, tf, strategy = "tf1d", camera = "0,0,1", size = "512x512", backend = "gl", out;
  bool camera_given = false;  // else: the anterior view, zoomed so that the volume fills the frame
  std::string background = "0,0,0", look_at, clip;
  std::optional<double> delta, t_constrict;
  std::vector<std::string> assignments;
  bool perspective = false, no_shading = false;
  float step = 0.5f;
};

render::Rgb parse_color(const std::string& text) {
  float r, g, b;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f%c", &r, &g, &b, &rest) != 3 || r < 0 || g < 0 || b < 0 || r > 1 || g > 1 || b > 1)
    throw usage_error("--background", fmt::format("expected r,g,b in [0,1], found '{}'", text));
  return {r, g, b};
}

int run_render(const RenderOptions& o) {
  using namespace render;
  auto size = parse_image_size(o.size, 8, 8192);
  ViewSettings view;
  view.width = size[0];
  view.height = size[1];
  view.camera = Camera::parse(o.camera, "--camera");
  view.camera.perspective = o.perspective;
  if (!o.look_at.empty()) {
    auto p = parse_numbers(o.look_at, 3, "--look-at", "x,y,z in mm from the volume's first corner");
    view.camera.look_at = std::array<double, 3>{p[0], p[1], p[2]};
  }
  const bool fill = !o.camera_given && !o.perspective;
  if (!o.clip.empty()) {
    auto c = parse_numbers(o.clip, 6, "--clip", "x0,y0,z0,x1,y1,z1 as fractions of the extent");
    view.clip = {{float(c[0]), float(c[1]), float(c[2])}, {float(c[3]), float(c[4]), float(c[5])}};
  }
  view.background = parse_color(o.background);
  view.shading.enabled = !o.no_shading;
  view.step_voxels = o.step;
  Backend backend = parse_backend(o.backend);
  if (full_extension(o.out) != ".png") throw usage_error("-o", fmt::format("expected an output file ending in .png, found '{}'", o.out));

  RenderScene scene;
  scene.tf = read_paraview_preset(o.tf);
  scene.intensity = read_intensity(o.volume);
  if (fill) view.camera.zoom = fill_zoom(view.camera, scene.intensity.geometry(), view.width, view.height);
  ClassificationInputs inputs;
  if (!o.map.empty()) inputs.stenosis_map = read_unit_map(o.map, scene.intensity.geometry());
  if (!o.selection.empty()) inputs.selection = read_volume<uint8_t>(o.selection);
  std::vector<std::string> assignments = o.assignments;
  if (o.delta) assignments.push_back(fmt::format("delta={}", *o.delta));
  // T_constrict: the option, else the map's sidecar (the level its detector chose).
  std::optional<double> t_constrict = o.t_constrict;
  const PluginInfo* info = Registry::instance().find(PluginKind::TransferFunction, o.strategy);
  const bool takes_t = info && std::any_of(info->params.begin(), info->params.end(),
                                           [](const ParamSpec& s) { return s.name == "t_constrict"; });
  if (!t_constrict && takes_t) t_constrict = sidecar_t_constrict(o.map);
  if (t_constrict) assignments.push_back(fmt::format("t_constrict={}", *t_constrict));
  scene.strategy = make_strategy(o.strategy, assignments, inputs);

  auto renderer = make_renderer(backend);
  renderer->load(scene);
  write_png(renderer->render(view), o.out);
  fmt::print("wrote {} ({}x{}, {}, strategy {})\n", o.out, view.width, view.height, renderer->describe(), o.strategy);
  return 0;
}

}  // namespace

Command render_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("render", "Ray-cast a volume with a 1-D TF and a classification strategy to a PNG");
  set_example(app, "stenomap render ct.mha --map map.mha --tf experiments/tf/ccta_coronary.json --strategy stenosis --delta 0.3 -o out.png");
  auto o = std::make_shared<RenderOptions>();
  app->add_option("volume", o->volume, "Intensity volume (HU)")->required();
  app->add_option("--map", o->map, "Stenosis map ([0,1] float or the 8-bit map)");
  app->add_option("--selection", o->selection, "Voxel selection, a uint8 label volume (for strategies that use one)");
  app->add_option("--tf", o->tf, "1-D TF as a ParaView JSON preset (x in HU)")->required();
  app->add_option("--strategy", o->strategy, "Classification strategy: tf1d, stenosis, ... (see `stenomap list tf`)")->capture_default_str();
  app->add_option("--delta", o->delta, "stenosis: modulation base delta in [0,1], eq. (3.14)");
  app->add_option("--t-constrict", o->t_constrict, "stenosis: threshold T_constrict in [0,1], eq. (3.12) (default: the map's .json sidecar, else the strategy's)");
  add_set_option(app, o->assignments);
  auto* camera = app->add_option("--camera", o->camera,
                                 "Azimuth, elevation (degrees) and zoom (1: the bounding sphere fits; default: an anterior "
                                 "view with the volume filling the frame)")
                     ->type_name("AZ,EL,ZOOM");
  app->add_flag("--perspective", o->perspective, "Perspective projection (default: orthographic)");
  app->add_option("--look-at", o->look_at, "Point the camera orbits, mm from the volume's first corner (default: its centre)")
      ->type_name("X,Y,Z");
  app->add_option("--clip", o->clip, "Clip box as fractions of the extent (default: 0,0,0,1,1,1)")->type_name("X0,Y0,Z0,X1,Y1,Z1");
  app->add_option("--size", o->size, "Image size")->type_name("WxH")->capture_default_str();
  app->add_option("--background", o->background, "Background colour")->type_name("R,G,B")->capture_default_str();
  app->add_option("--step", o->step, "Sampling step in voxels (of the smallest spacing)")->capture_default_str()->check(CLI::Range(0.01, 10.0));
  app->add_flag("--no-shading", o->no_shading, "No Blinn-Phong shading");
  app->add_option("--backend", o->backend, "gl (headless OpenGL 4.5) or cpu (reference)")->capture_default_str();
  app->add_option("-o,--output", o->out, "Output PNG")->required();
  return {app, [o, camera] {
            o->camera_given = camera->count() > 0;
            return run_render(*o);
          }};
}

STENOMAP_REGISTER_COMMAND(render, 50, render_command);

}  // namespace stenomap::cli
