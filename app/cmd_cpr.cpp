// stenomap cpr <ct> --lesions lesions.json: the reading views of the lumen-profile
// detector's output: a straightened CPR per branch with its lesions marked and labelled,
// cross-sections at each lesion's centre and reference points, and a diameter profile
// plot per branch (SVG).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "app/command.h"
#include "framework/render/cpr.h"
#include "framework/render/scene_inputs.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "methods/lumen/lesion_files.h"
#include "reports/line_plot.h"

namespace stenomap::cli {
namespace {

struct CprCliOptions {
  std::string volume, lesions, map, branch = "all", out, profile_dir;
  double half_width_mm = 6, pixel_mm = 0.2, window = 800, level = 200;
};

constexpr render::Rgb kLesionColour{1.0f, 0.25f, 0.2f}, kText{1, 1, 1}, kReference{0.4f, 0.8f, 1.0f};

std::vector<int> chosen_branches(const LesionReading& r, const std::string& which) {
  std::vector<int> ids;
  for (const auto& b : r.branches)
    if (b.points_mm.size() >= 2 && (which == "all" || which == std::to_string(b.id))) ids.push_back(b.id);
  if (ids.empty())
    throw usage_error("--branch", fmt::format("expected all or a branch id of the lesions file (0..{}), got {}",
                                              r.branches.empty() ? 0 : r.branches.size() - 1, which));
  return ids;
}

// The diameter profile of one branch: lumen diameter and reference against arc length,
// the lesions shaded with their minimal lumen diameter and degree.
LinePlot profile_plot(const ProfileBranch& b, const nlohmann::json& lesions) {
  LinePlot plot;
  plot.title = fmt::format("branch {}: lumen diameter", b.id);
  plot.x_label = "arc length (mm)";
  plot.y_label = "diameter (mm)";
  plot.x_from_zero = true;
  PlotSeries d{"lumen diameter", {}, {}, "#1f77b4"}, ref{"reference", {}, {}, "#2ca02c"};
  d.markers = ref.markers = false;
  ref.dashed = true;
  for (size_t k = 0; k < b.arc_mm.size(); ++k) {
    if (std::isfinite(b.diameter_mm[k])) d.points.push_back({b.arc_mm[k], b.diameter_mm[k]});
    if (std::isfinite(b.reference_mm[k])) ref.points.push_back({b.arc_mm[k], b.reference_mm[k]});
  }
  plot.series = {d, ref};
  for (const auto& l : lesions)
    if (l.value("branch", -1) == b.id)
      plot.bands.push_back({l.value("start_arc_mm", 0.0), l.value("end_arc_mm", 0.0),
                            fmt::format("L{} {:.0f} %, MLD {:.2f}", l.value("id", 0), l.value("degree_percent", 0.0),
                                        l.value("mld_mm", 0.0)),
                            l.value("significant", false) ? "#d62728" : "#ff7f0e"});
  return plot;
}

int run_cpr(const CprCliOptions& c) {
  using namespace render;
  const LesionReading reading = read_lesion_files(c.lesions);
  const std::vector<int> ids = chosen_branches(reading, c.branch);
  const Volume<float> volume = read_intensity(c.volume);
  CprOptions o;
  o.half_width_mm = c.half_width_mm;
  o.pixel_mm = c.pixel_mm;
  o.window = c.window;
  o.level = c.level;
  if (!c.map.empty()) o.map = read_unit_map(c.map, volume.geometry());
  const CprOptions xs_options = [&] {
    CprOptions x = o;
    x.half_width_mm = std::min(o.half_width_mm, 4.0);
    x.pixel_mm = 2 * x.half_width_mm / 48;  // 48 x 48 pixels
    return x;
  }();
  const int header = 24, gap = 8, xs = 48;
  const int annotation = gap + 3 * (xs + 2) + 68;  // beside a lesion: three cross-sections and its label

  // One column per branch: its CPR strip, then, beside each lesion, its cross-sections
  // (proximal reference, centre, distal reference) and its label.
  std::vector<Image> strips;
  std::vector<std::vector<std::pair<int, std::vector<Image>>>> beside(ids.size());
  int height = 0, width = gap;
  for (size_t n = 0; n < ids.size(); ++n) {
    const ProfileBranch& b = reading.branches[ids[n]];
    const CprPath path(b.points_mm);
    Image strip = render_straightened_cpr(volume, path, o);
    bool has_lesion = false;
    for (const auto& l : reading.lesions) {
      if (l.value("branch", -1) != b.id) continue;
      has_lesion = true;
      const double s0 = l.value("start_arc_mm", 0.0), s1 = l.value("end_arc_mm", 0.0);
      const int y0 = static_cast<int>(std::lround(s0 / o.pixel_mm)), y1 = static_cast<int>(std::lround(s1 / o.pixel_mm));
      for (int y : {y0, y1}) {  // ticks at the lesion's ends on both edges of the strip
        draw_line(strip, 0, y, 6, y, kLesionColour);
        draw_line(strip, strip.width - 7, y, strip.width - 1, y, kLesionColour);
      }
      draw_line(strip, 0, y0, 0, y1, kLesionColour);
      draw_line(strip, strip.width - 1, y0, strip.width - 1, y1, kLesionColour);
      // The lesion's centre: as the detector placed it (its most severe point); files
      // from before centre_arc_mm was written: the point of minimal diameter.
      double centre = 0.5 * (s0 + s1), best = INFINITY;
      if (l.contains("centre_arc_mm")) centre = l.value("centre_arc_mm", centre);
      else
        for (size_t k = 0; k < b.arc_mm.size(); ++k)
          if (b.arc_mm[k] >= s0 && b.arc_mm[k] <= s1 && std::isfinite(b.diameter_mm[k]) && b.diameter_mm[k] < best)
            best = b.diameter_mm[k], centre = b.arc_mm[k];
      std::vector<Image> views;
      for (double s : {s0 - 2.0, centre, s1 + 2.0}) views.push_back(render_cross_section(volume, path, std::clamp(s, 0.0, path.length_mm()), xs_options));
      beside[n].push_back({static_cast<int>(std::lround(centre / o.pixel_mm)), std::move(views)});
    }
    const int column = strip.width + (has_lesion ? annotation : 0);
    width += column + gap;
    height = std::max(height, strip.height);
    strips.push_back(std::move(strip));
  }
  Image canvas(width, header + height + xs + gap);
  int x = gap;
  for (size_t n = 0; n < ids.size(); ++n) {
    const Image& strip = strips[n];
    draw_text(canvas, fmt::format("branch {}", ids[n]), x, 16, kText);
    blit(canvas, strip, x, header);
    int extra = 0;
    size_t lesion = 0;
    for (const auto& l : reading.lesions) {
      if (l.value("branch", -1) != ids[n]) continue;
      const auto& [row, views] = beside[n][lesion++];
      const int top = std::clamp(header + row - xs / 2, header, header + height);
      int vx = x + strip.width + gap;
      for (size_t v = 0; v < views.size(); ++v) {
        blit(canvas, views[v], vx, top);
        if (v != 1) draw_text(canvas, "ref", vx + 2, top + xs - 4, kReference, 0.3);
        vx += xs + 2;
      }
      draw_line(canvas, x + strip.width, header + row, x + strip.width + gap - 1, header + row, kLesionColour);
      draw_text(canvas, fmt::format("L{} {:.0f}%", l.value("id", 0), l.value("degree_percent", 0.0)), vx + 2, top + 14,
                kLesionColour);
      draw_text(canvas, l.value("plaque", std::string()), vx + 2, top + 30, kText, 0.35);
      extra = annotation;
    }
    x += strip.width + extra + gap;
  }
  write_png(canvas, c.out);
  fmt::print("wrote {} ({}x{}, {} branch{}, {:g} mm per pixel along the vessel)\n", c.out, canvas.width, canvas.height,
             ids.size(), ids.size() == 1 ? "" : "es", o.pixel_mm);
  if (!c.profile_dir.empty()) {
    ensure_directory(c.profile_dir);
    for (int id : ids) {
      const std::string path = (std::filesystem::path(c.profile_dir) / fmt::format("branch_{}.svg", id)).string();
      write_text_atomically(path, render_svg(profile_plot(reading.branches[id], reading.lesions)));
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
