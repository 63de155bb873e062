#include "framework/render/render_panel.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "framework/render/paraview_preset.h"
#include "framework/util/error.h"

namespace stenomap::render {
namespace {

namespace fs = std::filesystem;

std::string resolve(const std::string& base, const std::string& path) {
  return fs::path(path).is_absolute() ? path : (fs::path(base) / path).lexically_normal().string();
}

Rgb rgb_of(const std::vector<double>& v) { return {float(v[0]), float(v[1]), float(v[2])}; }

// tf: {name, colors: [[x, r, g, b], ...], opacity: [[x, alpha], ...]}
TransferFunction1D inline_tf(const FigureReader& r, const YAML::Node& n) {
  r.keys(n, "tf", {"name", "colors", "opacity"});
  TransferFunction1D tf;
  tf.name = r.scalar<std::string>(n, "name", "inline", "a name");
  auto rows = [&](const char* key, size_t width) {
    std::vector<std::vector<double>> out;
    const YAML::Node list = n[key];
    if (!list) return out;
    if (!list.IsSequence()) r.fail(list, std::string("tf.") + key, "expected a list of points");
    for (const auto& e : list) {
      std::vector<double> row;
      try {
        row = e.as<std::vector<double>>();
      } catch (const YAML::Exception&) {
      }
      if (row.size() != width) r.fail(e, std::string("tf.") + key, fmt::format("expected points of {} numbers", width));
      out.push_back(row);
    }
    return out;
  };
  for (const auto& c : rows("colors", 4)) tf.colors.push_back({c[0], float(c[1]), float(c[2]), float(c[3])});
  for (const auto& o : rows("opacity", 2)) tf.opacity.push_back({o[0], float(o[1])});
  auto sorted = [](const auto& v) { return std::is_sorted(v.begin(), v.end(), [](auto& a, auto& b) { return a.x < b.x; }); };
  if (!sorted(tf.colors) || !sorted(tf.opacity)) r.fail(n, "tf", "expected control points sorted by x");
  if (tf.colors.empty()) r.fail(n, "tf.colors", "expected at least one colour point");
  return tf;
}

}  // namespace

YAML::Node FigureReader::load(const std::string& what) const {
  if (!fs::is_regular_file(file_)) throw usage_error(file_, fmt::format("no such {} file", what));
  try {
    return YAML::LoadFile(file_);
  } catch (const YAML::ParserException& e) {
    throw usage_error(fmt::format("{}:{}", file_, e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

void FigureReader::fail(const YAML::Node& at, const std::string& key, const std::string& why) const {
  const YAML::Mark m = at.Mark();
  throw usage_error(fmt::format("{}:{}: {}", file_, m.line + 1, key), why);
}

void FigureReader::keys(const YAML::Node& n, const std::string& where, const std::vector<std::string>& allowed) const {
  if (!n.IsMap()) fail(n, where, "expected a map of keys");
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) fail(kv.first, where, "a key must be a plain name, not a list or map");
    auto k = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::string hint = closest_name(k, allowed);
      fail(kv.first, where + "." + k, hint.empty() ? "unknown key" : fmt::format("unknown key (did you mean '{}'?)", hint));
    }
  }
}

std::vector<double> FigureReader::numbers(const YAML::Node& n, const std::string& key, std::vector<double> fallback,
                                          size_t count) const {
  if (!n[key]) return fallback;
  auto v = scalar<std::vector<double>>(n, key, {}, "a list of numbers");
  if (v.size() != count) fail(n[key], key, fmt::format("expected a list of {} numbers", count));
  return v;
}

std::string parameter_text(const YAML::Node& n) {
  if (!n.IsSequence()) return n.as<std::string>();
  std::string s;
  for (const auto& e : n) s += (s.empty() ? "" : ",") + e.as<std::string>();
  return s;
}

std::vector<std::string> RenderPanel::assignments() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : set) out.push_back(k + "=" + v);
  return out;
}

const std::vector<std::string>& render_panel_keys() {
  static const std::vector<std::string> keys{"volume", "volume_is_map", "map", "selection", "tf", "strategy", "set",
                                             "camera", "look_at", "perspective", "fov", "background", "clip", "step", "shading"};
  return keys;
}

RenderPanel read_render_panel(const FigureReader& r, const YAML::Node& p, const std::string& yaml_dir,
                              const std::string& data_dir, std::array<int, 2> size) {
  RenderPanel panel;
  panel.volume = resolve(data_dir, r.scalar<std::string>(p, "volume", "", "a path"));
  panel.volume_is_map = r.scalar<bool>(p, "volume_is_map", false, "true or false");
  if (p["map"]) panel.map = resolve(data_dir, r.scalar<std::string>(p, "map", "", "a path"));
  if (p["selection"]) panel.selection = resolve(data_dir, r.scalar<std::string>(p, "selection", "", "a path"));
  if (!p["tf"]) r.fail(p, "tf", "missing: a ParaView preset for the 1-D TF (a path, or inline colors and opacity)");
  panel.tf = p["tf"].IsMap() ? inline_tf(r, p["tf"])
                             : read_paraview_preset(resolve(yaml_dir, r.scalar<std::string>(p, "tf", "", "a path")));
  panel.strategy = r.scalar<std::string>(p, "strategy", "tf1d", "a strategy name");
  if (p["set"]) {
    if (!p["set"].IsMap()) r.fail(p["set"], "set", "expected a map of parameter: value");
    for (const auto& kv : p["set"]) panel.set.emplace_back(kv.first.as<std::string>(), parameter_text(kv.second));
  }
  ViewSettings& view = panel.view;
  view.width = size[0];
  view.height = size[1];
  auto cam = r.numbers(p, "camera", {0, 0, 1}, 3);
  if (!(cam[2] > 0)) r.fail(p["camera"], "camera", "expected azimuth, elevation and a zoom > 0");
  view.camera.azimuth_deg = cam[0];
  view.camera.elevation_deg = cam[1];
  view.camera.zoom = cam[2];
  view.camera.perspective = r.scalar<bool>(p, "perspective", false, "true or false");
  view.camera.fov_deg = r.scalar<double>(p, "fov", view.camera.fov_deg, "a vertical field of view in degrees");
  if (!(view.camera.fov_deg > 1 && view.camera.fov_deg < 170)) r.fail(p["fov"], "fov", "expected a field of view between 1 and 170 degrees");
  if (p["look_at"]) {
    auto at = r.numbers(p, "look_at", {}, 3);
    view.camera.look_at = std::array<double, 3>{at[0], at[1], at[2]};
  }
  auto bg = r.numbers(p, "background", {0, 0, 0}, 3);
  if (std::any_of(bg.begin(), bg.end(), [](double v) { return v < 0 || v > 1; }))
    r.fail(p["background"], "background", "expected r, g, b in [0,1]");
  view.background = rgb_of(bg);
  auto clip = r.numbers(p, "clip", {0, 0, 0, 1, 1, 1}, 6);
  view.clip = {{float(clip[0]), float(clip[1]), float(clip[2])}, {float(clip[3]), float(clip[4]), float(clip[5])}};
  view.step_voxels = r.scalar<float>(p, "step", view.step_voxels, "a step in voxels");
  if (!(view.step_voxels > 0.01f)) r.fail(p["step"], "step", "expected a step above 0.01 voxels");
  view.shading.enabled = r.scalar<bool>(p, "shading", true, "true or false");
  return panel;
}

std::string shortest_text(double v) { return fmt::format("{}", v); }
std::string shortest_text(float v) { return fmt::format("{}", v); }
std::vector<std::string> shortest_texts(const std::vector<double>& v) {
  std::vector<std::string> out;
  for (double x : v) out.push_back(shortest_text(x));
  return out;
}

void emit_render_panel(YAML::Emitter& out, const RenderPanel& panel) {
  const ViewSettings& v = panel.view;
  auto list = [&](std::vector<std::string> items) { out << YAML::Flow << items; };
  out << YAML::Key << "volume" << YAML::Value << panel.volume;
  if (panel.volume_is_map) out << YAML::Key << "volume_is_map" << YAML::Value << true;
  if (!panel.map.empty()) out << YAML::Key << "map" << YAML::Value << panel.map;
  if (!panel.selection.empty()) out << YAML::Key << "selection" << YAML::Value << panel.selection;
  out << YAML::Key << "tf" << YAML::Value << YAML::BeginMap << YAML::Key << "name" << YAML::Value << panel.tf.name;
  out << YAML::Key << "colors" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : panel.tf.colors) list({shortest_text(c.x), shortest_text(c.r), shortest_text(c.g), shortest_text(c.b)});
  out << YAML::EndSeq << YAML::Key << "opacity" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : panel.tf.opacity) list({shortest_text(o.x), shortest_text(o.alpha)});
  out << YAML::EndSeq << YAML::EndMap;
  out << YAML::Key << "strategy" << YAML::Value << panel.strategy;
  out << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, val] : panel.set) {
    out << YAML::Key << k << YAML::Value;
    if (val.size() >= 2 && val.front() == '[' && val.back() == ']') {  // a list parameter, "[0, 0, 1]"
      std::vector<std::string> items;
      std::string item;
      for (char ch : val.substr(1, val.size() - 2)) {
        if (ch == ',') items.push_back(item), item.clear();
        else if (ch != ' ') item += ch;
      }
      items.push_back(item);
      list(items);
    } else {
      out << val;
    }
  }
  out << YAML::EndMap;
  out << YAML::Key << "camera" << YAML::Value;
  list(shortest_texts({v.camera.azimuth_deg, v.camera.elevation_deg, v.camera.zoom}));
  if (v.camera.look_at) {
    out << YAML::Key << "look_at" << YAML::Value;
    list(shortest_texts(std::vector<double>(v.camera.look_at->begin(), v.camera.look_at->end())));
  }
  out << YAML::Key << "perspective" << YAML::Value << v.camera.perspective;
  out << YAML::Key << "fov" << YAML::Value << shortest_text(v.camera.fov_deg);
  out << YAML::Key << "background" << YAML::Value;
  list({shortest_text(v.background.r), shortest_text(v.background.g), shortest_text(v.background.b)});
  out << YAML::Key << "clip" << YAML::Value;
  list({shortest_text(v.clip.lo[0]), shortest_text(v.clip.lo[1]), shortest_text(v.clip.lo[2]), shortest_text(v.clip.hi[0]),
        shortest_text(v.clip.hi[1]), shortest_text(v.clip.hi[2])});
  out << YAML::Key << "step" << YAML::Value << shortest_text(v.step_voxels);
  out << YAML::Key << "shading" << YAML::Value << v.shading.enabled;
}

}  // namespace stenomap::render
