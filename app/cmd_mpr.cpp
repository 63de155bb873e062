// stenomap mpr <volume>: axial, coronal and sagittal slices with the map as an overlay.
#include <fmt/format.h>

#include "app/command.h"
#include "framework/render/mpr.h"
#include "framework/render/scene_inputs.h"

namespace stenomap::cli {

namespace {

struct MprCliOptions {
  std::string volume, map, at, roi, out;
  double window = 800, level = 200, pixel_mm = 0;
  int height = 400;
};

int run_mpr(const MprCliOptions& c) {
  using namespace render;
  MprOptions o;
  o.map_style = MprOptions::MapStyle::Degree;
  o.window = c.window;
  o.level = c.level;
  o.pixel_mm = c.pixel_mm;
  if (!c.at.empty()) {
    auto at = parse_integers(c.at, 3, "--at");
    o.at = {at[0], at[1], at[2]};
  }
  if (!c.roi.empty()) {
    auto r = parse_integers(c.roi, 6, "--roi");
    o.roi = std::array<int64_t, 6>{r[0], r[1], r[2], r[3], r[4], r[5]};
  }
  Volume<float> volume = read_intensity(c.volume);
  if (!c.map.empty()) o.map = read_unit_map(c.map, volume.geometry());
  // The reading layout (each pane the same height, orientation letters) unless a fixed
  // physical scale is asked for with --pixel.
  Image image = c.pixel_mm > 0 ? render_mpr(volume, o) : render_mpr_panes(volume, o, c.height);
  write_png(image, c.out);
  fmt::print("wrote {} ({}x{})\n", c.out, image.width, image.height);
  return 0;
}

}  // namespace

Command mpr_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("mpr", "Axial, coronal and sagittal slices side by side (one height, orientation letters), with the stenosis map as an overlay");
  set_example(app, "stenomap mpr ct.mha --map map.mha --at 256,240,150 --roi 230,220,140,280,260,160 -o mpr.png");
  auto o = std::make_shared<MprCliOptions>();
  app->add_option("volume", o->volume, "Intensity volume (HU)")->required();
  app->add_option("--map", o->map, "Stenosis map, drawn in green, brighter for a higher degree");
  app->add_option("--at", o->at, "Voxel the three slices go through (default: the centre)")->type_name("X,Y,Z");
  app->add_option("--roi", o->roi, "ROI box outline, inclusive voxel indices")->type_name("X0,Y0,Z0,X1,Y1,Z1");
  app->add_option("--window", o->window, "Window width (HU)")->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--level", o->level, "Window level (HU)")->capture_default_str();
  app->add_option("--height", o->height, "Pane height in pixels: each plane scaled to it, letters at its edges")
      ->capture_default_str()->check(CLI::Range(16, 8192));
  app->add_option("--pixel", o->pixel_mm, "Instead: one pixel size in mm for all three planes, side by side")
      ->check(CLI::NonNegativeNumber);
  app->add_option("-o,--output", o->out, "Output PNG")->required();
  return {app, [o] { return run_mpr(*o); }};
}

STENOMAP_REGISTER_COMMAND(mpr, 51, mpr_command);

}  // namespace stenomap::cli
