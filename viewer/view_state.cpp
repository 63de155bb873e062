#include "viewer/view_state.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/provenance.h"

namespace stenomap::viewer {
namespace {

const std::vector<std::string> kModes{"none", "roi", "brush", "kmeans"};

std::vector<std::string> text_list(const render::FigureReader& r, const YAML::Node& n, const std::string& key) {
  return r.scalar<std::vector<std::string>>(n, key, {}, "a list of names");
}

}  // namespace

const char* to_string(SelectionMode m) { return kModes[size_t(m)].c_str(); }

namespace {
ViewState load_view_state_unguarded(const std::string& path);
}  // namespace

ViewState load_view_state(const std::string& path) {
  return render::FigureReader(path).guard([&] { return load_view_state_unguarded(path); });
}

namespace {
ViewState load_view_state_unguarded(const std::string& path) {
  namespace fs = std::filesystem;
  render::FigureReader r(path);
  const YAML::Node root = r.load("state");
  r.keys(root, "state", {"title", "panel_size", "backend", "panels", "view"});
  ViewState s;
  s.title = r.scalar<std::string>(root, "title", "", "a title");
  auto size = r.numbers(root, "panel_size", {512, 512}, 2);
  if (size[0] < 8 || size[1] < 8 || size[0] > 4096 || size[1] > 4096)
    r.fail(root["panel_size"], "panel_size", "expected a width and height between 8 and 4096 pixels");
  s.backend = r.scalar<std::string>(root, "backend", "gl", "gl or cpu");
  if (s.backend != "gl" && s.backend != "cpu") r.fail(root["backend"], "backend", "expected gl or cpu");
  const YAML::Node panels = root["panels"];
  if (!panels || !panels.IsSequence() || panels.size() != 1)
    r.fail(panels ? panels : root, "panels", "expected one render panel (the 3D view)");
  const YAML::Node p = panels[0];
  std::vector<std::string> allowed{"caption", "kind"};
  allowed.insert(allowed.end(), render::render_panel_keys().begin(), render::render_panel_keys().end());
  r.keys(p, "panels[0]", allowed);
  if (r.scalar<std::string>(p, "kind", "render", "render") != "render") r.fail(p["kind"], "kind", "expected a render panel");
  if (!p["volume"]) r.fail(p, "panels[0].volume", "missing: the intensity volume");
  s.panel = render::read_render_panel(r, p, fs::path(path).parent_path().string(), ".", {int(size[0]), int(size[1])});

  const YAML::Node v = root["view"];
  if (!v) return s;
  r.keys(v, "view", {"features", "lesions", "crosshair", "window", "level", "roi", "clip_to_roi", "follow_crosshair", "axes", "inverted",
                     "brush", "selection", "kmeans"});
  s.features = r.scalar<std::string>(v, "features", "", "a path");
  s.lesions = r.scalar<std::string>(v, "lesions", "", "a path to lesions.json");
  auto at = r.numbers(v, "crosshair", {-1, -1, -1}, 3);
  for (int a = 0; a < 3; ++a) s.crosshair[a] = int64_t(at[a]);
  s.window = r.scalar<double>(v, "window", s.window, "a window width in HU");
  if (!(s.window > 0)) r.fail(v["window"], "window", "expected a window width > 0 HU");
  s.level = r.scalar<double>(v, "level", s.level, "a level in HU");
  if (v["roi"]) {
    auto roi = r.numbers(v, "roi", {}, 6);
    s.roi = std::array<int64_t, 6>{};
    for (int i = 0; i < 6; ++i) (*s.roi)[i] = int64_t(roi[i]);
    for (int a = 0; a < 3; ++a)
      if ((*s.roi)[a] > (*s.roi)[a + 3]) r.fail(v["roi"], "roi", "expected x0,y0,z0,x1,y1,z1 with each low <= high");
  }
  s.clip_to_roi = r.scalar<bool>(v, "clip_to_roi", false, "true or false");
  s.follow_crosshair = r.scalar<bool>(v, "follow_crosshair", false, "true or false");
  s.axes = text_list(r, v, "axes");
  s.inverted = text_list(r, v, "inverted");
  if (v["brush"]) {
    if (!v["brush"].IsMap()) r.fail(v["brush"], "brush", "expected a map of axis: [low, high]");
    for (const auto& kv : v["brush"]) {
      auto range = r.numbers(v["brush"], kv.first.as<std::string>(), {}, 2);
      s.brush[kv.first.as<std::string>()] = {std::min(range[0], range[1]), std::max(range[0], range[1])};
    }
  }
  auto mode = r.scalar<std::string>(v, "selection", "none", "none, roi, brush or kmeans");
  auto it = std::find(kModes.begin(), kModes.end(), mode);
  if (it == kModes.end()) r.fail(v["selection"], "selection", fmt::format("expected none, roi, brush or kmeans, found '{}'", mode));
  s.selection = SelectionMode(it - kModes.begin());
  if (const YAML::Node km = v["kmeans"]) {
    r.keys(km, "kmeans", {"k", "cluster", "seed"});
    s.k = r.scalar<int>(km, "k", s.k, "an integer");
    if (s.k < 2 || s.k > 16) r.fail(km["k"], "kmeans.k", "expected k between 2 and 16");
    s.cluster = r.scalar<int>(km, "cluster", 0, "a cluster rank");
    if (s.cluster < 0 || s.cluster >= s.k) r.fail(km["cluster"], "kmeans.cluster", "expected a rank from 0 to k - 1");
    s.seed = r.scalar<uint64_t>(km, "seed", 1, "an integer seed");
  }
  return s;
}
}  // namespace

std::string view_state_yaml(const ViewState& s) {
  YAML::Emitter out;
  out << YAML::Comment(fmt::format("stenomap view state (stenomap {}): `stenomap figure` renders its 3D pane, "
                                   "`stenomap view --state` reopens it",
                                   code_version()));
  out << YAML::BeginMap;
  if (!s.title.empty()) out << YAML::Key << "title" << YAML::Value << s.title;
  out << YAML::Key << "panel_size" << YAML::Value << YAML::Flow << std::vector<int>{s.panel.view.width, s.panel.view.height};
  out << YAML::Key << "backend" << YAML::Value << s.backend;
  out << YAML::Key << "panels" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  out << YAML::Key << "caption" << YAML::Value << "3D view";
  out << YAML::Key << "kind" << YAML::Value << "render";
  render::emit_render_panel(out, s.panel);
  out << YAML::EndMap << YAML::EndSeq;

  out << YAML::Key << "view" << YAML::Value << YAML::BeginMap;
  if (!s.features.empty()) out << YAML::Key << "features" << YAML::Value << s.features;
  if (!s.lesions.empty()) out << YAML::Key << "lesions" << YAML::Value << s.lesions;
  out << YAML::Key << "crosshair" << YAML::Value << YAML::Flow << std::vector<int64_t>(s.crosshair.begin(), s.crosshair.end());
  out << YAML::Key << "window" << YAML::Value << render::shortest_text(s.window) << YAML::Key << "level" << YAML::Value
      << render::shortest_text(s.level);
  if (s.roi) out << YAML::Key << "roi" << YAML::Value << YAML::Flow << std::vector<int64_t>(s.roi->begin(), s.roi->end());
  out << YAML::Key << "clip_to_roi" << YAML::Value << s.clip_to_roi;
  out << YAML::Key << "follow_crosshair" << YAML::Value << s.follow_crosshair;
  if (!s.axes.empty()) out << YAML::Key << "axes" << YAML::Value << YAML::Flow << s.axes;
  if (!s.inverted.empty()) out << YAML::Key << "inverted" << YAML::Value << YAML::Flow << s.inverted;
  if (!s.brush.empty()) {
    out << YAML::Key << "brush" << YAML::Value << YAML::BeginMap;
    for (const auto& [axis, range] : s.brush)
      out << YAML::Key << axis << YAML::Value << YAML::Flow << render::shortest_texts({range[0], range[1]});
    out << YAML::EndMap;
  }
  out << YAML::Key << "selection" << YAML::Value << to_string(s.selection);
  out << YAML::Key << "kmeans" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "k" << YAML::Value << s.k
      << YAML::Key << "cluster" << YAML::Value << s.cluster << YAML::Key << "seed" << YAML::Value << s.seed << YAML::EndMap;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void save_view_state(const ViewState& state, const std::string& path) {
  const std::string text = view_state_yaml(state);
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp);
    f << text;
    if (!f.flush()) throw runtime_error(path, "cannot write the state file");
  });
}

}  // namespace stenomap::viewer
