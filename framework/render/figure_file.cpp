#include "framework/render/figure_file.h"

#include <fmt/format.h>

namespace stenomap::render {

namespace {

FigurePanel read_panel(const FigureReader& r, const YAML::Node& p, size_t i) {
  std::vector<std::string> allowed{"caption", "kind", "at", "window", "level", "roi", "lesions", "branch", "half_width_mm", "pixel_mm"};
  allowed.insert(allowed.end(), render_panel_keys().begin(), render_panel_keys().end());
  r.keys(p, fmt::format("panels[{}]", i), allowed);
  FigurePanel f;
  f.node = p;
  f.kind = r.scalar<std::string>(p, "kind", "render", "render, mpr or cpr");
  if (f.kind != "render" && f.kind != "mpr" && f.kind != "cpr")
    r.fail(p["kind"], "kind", fmt::format("expected render, mpr or cpr, found '{}'", f.kind));
  if (f.kind == "cpr" && !p["lesions"]) r.fail(p, fmt::format("panels[{}].lesions", i), "missing: the lesions.json of `stenomap lesions`");
  if (!p["volume"]) r.fail(p, fmt::format("panels[{}].volume", i), "missing: the intensity volume of the panel");
  if (f.kind == "render" && !p["tf"]) r.fail(p, fmt::format("panels[{}].tf", i), "missing: a ParaView preset for the 1-D TF");
  f.caption = r.scalar<std::string>(p, "caption", "", "a caption");
  f.volume = r.scalar<std::string>(p, "volume", "", "a path");
  f.volume_is_map = r.scalar<bool>(p, "volume_is_map", false, "true or false");
  f.map = r.scalar<std::string>(p, "map", "", "a path");
  if (f.kind == "mpr") {
    auto at = r.numbers(p, "at", {-1, -1, -1}, 3);
    for (int a = 0; a < 3; ++a) f.mpr.at[a] = int64_t(at[a]);
    f.mpr.window = r.scalar<double>(p, "window", f.mpr.window, "a window width in HU");
    f.mpr.level = r.scalar<double>(p, "level", f.mpr.level, "a level in HU");
    if (p["roi"]) {
      auto roi = r.numbers(p, "roi", {}, 6);
      f.mpr.roi = std::array<int64_t, 6>{};
      for (int k = 0; k < 6; ++k) (*f.mpr.roi)[k] = int64_t(roi[k]);
    }
  }
  if (f.kind == "cpr") {
    f.lesions = r.scalar<std::string>(p, "lesions", "", "a path");
    f.branch = r.scalar<std::string>(p, "branch", "all", "all or a branch id");
    CprOptions& o = f.cpr;
    o.window = r.scalar<double>(p, "window", o.window, "a window width in HU");
    o.level = r.scalar<double>(p, "level", o.level, "a level in HU");
    o.pixel_mm = r.scalar<double>(p, "pixel_mm", o.pixel_mm, "mm per pixel along the vessel");
    o.half_width_mm = r.scalar<double>(p, "half_width_mm", o.half_width_mm, "mm on each side of the centreline");
    if (!(o.pixel_mm >= 0.02 && o.pixel_mm <= 5)) r.fail(p["pixel_mm"], "pixel_mm", "expected 0.02 to 5 mm per pixel");
    if (!(o.half_width_mm >= 1 && o.half_width_mm <= 50)) r.fail(p["half_width_mm"], "half_width_mm", "expected 1 to 50 mm");
  }
  return f;
}

}  // namespace

FigureFile read_figure_file(const FigureReader& r) {
  FigureFile f;
  f.root = r.load("figure");
  const YAML::Node& root = f.root;
  return r.guard([&] {
    // `view` holds what `stenomap view` saves besides its 3D panel; a figure ignores it.
    r.keys(root, "figure", {"title", "panel_size", "backend", "panels", "view"});
    auto size = r.numbers(root, "panel_size", {320, 320}, 2);
    if (!(size[0] >= 8 && size[1] >= 8 && size[0] <= 8192 && size[1] <= 8192))
      r.fail(root["panel_size"], "panel_size", "expected a width and height between 8 and 8192 pixels");
    f.panel_size = {int(size[0]), int(size[1])};
    f.backend = r.scalar<std::string>(root, "backend", "", "gl or cpu");
    f.title = r.scalar<std::string>(root, "title", "", "a title");
    const YAML::Node panels = root["panels"];
    if (!panels || !panels.IsSequence() || panels.size() == 0) r.fail(root, "panels", "expected a list of panels");
    for (size_t i = 0; i < panels.size(); ++i) f.panels.push_back(read_panel(r, panels[i], i));
    return f;
  });
}

}  // namespace stenomap::render
