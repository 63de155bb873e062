// stenomap cpr <ct> --lesions lesions.json: the reading views of the lumen-profile
// detector's output: a straightened CPR per branch with its lesions marked and labelled,
// cross-sections at each lesion's centre and reference points, and a diameter profile
// plot per branch (SVG).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "app/command.h"
#include "framework/render/cpr_reading.h"
#include "framework/render/scene_inputs.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "reports/lesion_profile_plot.h"

namespace stenomap::cli {
namespace {

struct CprCliOptions {
  std::string volume, lesions, map, branch = "all", out, profile_dir;
  double half_width_mm = 6, pixel_mm = 0.2, window = 800, level = 200;
};

int run_cpr(const CprCliOptions& c) {
  using namespace render;
  const LesionReading reading = read_lesion_files(c.lesions);
  const std::vector<int> ids = chosen_branches(reading, c.branch, "--branch");
  const Volume<float> volume = read_intensity(c.volume);
  CprOptions o;
  o.half_width_mm = c.half_width_mm;
  o.pixel_mm = c.pixel_mm;
  o.window = c.window;
  o.level = c.level;
  if (!c.map.empty()) o.map = read_unit_map(c.map, volume.geometry());
  const Image canvas = render_cpr_montage(volume, reading, ids, o);
  write_png(canvas, c.out);
  fmt::print("wrote {} ({}x{}, {} branch{}, {:g} mm per pixel along the vessel)\n", c.out, canvas.width, canvas.height,
             ids.size(), ids.size() == 1 ? "" : "es", o.pixel_mm);
  if (!c.profile_dir.empty()) {
    ensure_directory(c.profile_dir);
    for (int id : ids) {
      const std::string path = (std::filesystem::path(c.profile_dir) / fmt::format("branch_{}.svg", id)).string();
      write_text_atomically(path, render_svg(lesion_profile_plot(reading.branches[id], reading.lesions)));
    }
    fmt::print("wrote {} diameter profile{} to {}\n", ids.size(), ids.size() == 1 ? "" : "s", c.profile_dir);
  }
  return 0;
}

}  // namespace

Command cpr_command(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "cpr", "Straightened CPR per branch with lesions marked, cross-sections at each lesion, diameter profile plots");
  set_example(app, "stenomap lesions ct.mha -o out/lesions.json --map out/map.mha\n"
                   "  stenomap cpr ct.mha --lesions out/lesions.json --map out/map.mha -o out/cpr.png --profile out/profiles");
  auto o = std::make_shared<CprCliOptions>();
  app->add_option("volume", o->volume, "CT volume (HU)")->required();
  app->add_option("--lesions", o->lesions, "lesions.json of `stenomap lesions` (its .centrelines.csv beside it)")->required();
  app->add_option("--branch", o->branch, "Branch id, or all")->capture_default_str();
  app->add_option("--map", o->map, "Stenosis map, drawn in green, brighter for a higher degree");
  app->add_option("--half-width", o->half_width_mm, "Half width of the CPR across the vessel (mm)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--pixel", o->pixel_mm, "Pixel size (mm)")->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--window", o->window, "Window width (HU)")->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--level", o->level, "Window level (HU)")->capture_default_str();
  app->add_option("--profile", o->profile_dir, "Also write branch_<id>.svg diameter profiles into this folder");
  app->add_option("-o,--output", o->out, "Output PNG")->required();
  return {app, [o] { return run_cpr(*o); }};
}

STENOMAP_REGISTER_COMMAND(cpr, 23, cpr_command);

}  // namespace stenomap::cli
