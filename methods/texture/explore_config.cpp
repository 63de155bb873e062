#include "methods/texture/explore_config.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/config/yaml_reader.h"
#include "framework/registry/parameter.h"
#include "framework/render/paraview_preset.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"

namespace stenomap::texture {

namespace {

class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  double probability(const YAML::Node& n, const std::string& key) const {
    double v = number(n, key);
    if (!(v > 0 && v < 1)) fail(n, fmt::format("'{}' must be in (0, 1), got {}", key, v));
    return v;
  }
  std::array<double, 2> range(const YAML::Node& n, const std::string& key) const {
    auto v = numbers(n, key, 2);
    if (!(v[0] <= v[1])) fail(n, fmt::format("'{}' must be [low, high] with low <= high", key));
    return {v[0], v[1]};
  }
  std::string axis(const YAML::Node& n, const std::string& key) const { return axis_named(text(n, key), n, key); }
  // `a` must be a feature column; errors point at `n`.
  std::string axis_named(const std::string& a, const YAML::Node& n, const std::string& key) const {
    const auto& known = feature_columns();
    if (std::find(known.begin(), known.end(), a) == known.end()) {
      std::string hint = closest_name(a, known);
      fail(n, fmt::format("'{}': unknown feature '{}'{}", key, a,
                          hint.empty() ? fmt::format(" (expected one of {})", fmt::join(known, ", "))
                                       : fmt::format(" (did you mean '{}'?)", hint)));
    }
    return a;
  }
  std::vector<std::string> axes(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(n, fmt::format("'{}' must be a list of feature names", key));
    std::vector<std::string> out;
    for (const auto& e : n) out.push_back(axis(e, key));
    return out;
  }
  std::map<std::string, std::array<double, 2>> ranges(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n, fmt::format("'{}' must map feature names to [low, high]", key));
    std::map<std::string, std::array<double, 2>> out;
    for (const auto& kv : n) out[axis(kv.first, key)] = range(kv.second, key + "." + kv.first.Scalar());
    return out;
  }
};

render::TransferFunction1D read_tf1d(const Reader& r, const YAML::Node& n, const std::string& dir) {
  r.keys(n, "tf1d", {"preset", "opacity", "colors"});
  if (n["preset"]) {
    if (n["opacity"] || n["colors"]) r.fail(n, "tf1d: give either preset or opacity/colors, not both");
    std::string p = r.text(n["preset"], "tf1d.preset");
    if (std::filesystem::path(p).is_relative()) p = (std::filesystem::path(dir) / p).string();
    return render::read_paraview_preset(p);
  }
  if (!n["opacity"]) r.fail(n, "tf1d needs 'opacity: [[x, alpha], ...]' or 'preset'");
  render::TransferFunction1D tf;
  tf.name = "explore";
  if (!n["opacity"].IsSequence() || n["opacity"].size() == 0) r.fail(n["opacity"], "'tf1d.opacity' must be a list of [x, alpha]");
  for (const auto& p : n["opacity"]) {
    auto v = r.numbers(p, "tf1d.opacity", 2);
    if (v[1] < 0 || v[1] > 1) r.fail(p, "'tf1d.opacity': alpha must be in [0, 1]");
    if (!tf.opacity.empty() && v[0] < tf.opacity.back().x) r.fail(p, "'tf1d.opacity': x must not decrease");
    tf.opacity.push_back({v[0], float(v[1])});
  }
  if (n["colors"]) {
    if (!n["colors"].IsSequence()) r.fail(n["colors"], "'tf1d.colors' must be a list of [x, r, g, b]");
    for (const auto& p : n["colors"]) {
      auto v = r.numbers(p, "tf1d.colors", 4);
      if (!tf.colors.empty() && v[0] < tf.colors.back().x) r.fail(p, "'tf1d.colors': x must not decrease");
      tf.colors.push_back({v[0], float(v[1]), float(v[2]), float(v[3])});
    }
  } else {
    tf.colors = {{tf.opacity.front().x, 0.85f, 0.85f, 0.85f}, {tf.opacity.back().x, 1.0f, 1.0f, 1.0f}};
  }
  return tf;
}

void read_features(const Reader& r, const YAML::Node& n, ExploreConfig& c) {
  r.keys(n, "features", {"r_max", "alpha_normality", "alpha_similarity", "discretisation", "bins", "bin_width",
                         "aggregation", "neighbourhood", "cache"});
  FeatureOptions& f = c.features;
  if (n["r_max"]) f.growing.r_max = r.integer(n["r_max"], "features.r_max", 1, 32);
  if (n["alpha_normality"]) f.growing.alpha_normality = r.probability(n["alpha_normality"], "features.alpha_normality");
  if (n["alpha_similarity"]) f.growing.alpha_similarity = r.probability(n["alpha_similarity"], "features.alpha_similarity");
  try {
    if (n["discretisation"]) f.discretisation.mode = discretisation_mode_from_string(r.text(n["discretisation"], "features.discretisation"));
    if (n["aggregation"]) f.aggregation = aggregation_from_string(r.text(n["aggregation"], "features.aggregation"));
  } catch (const Error& e) {
    r.fail(n["discretisation"] && !n["aggregation"] ? n["discretisation"] : n, e.what());
  }
  if (n["bins"]) f.discretisation.bins = r.integer(n["bins"], "features.bins", 1, 256);
  if (n["bin_width"]) {
    f.discretisation.bin_width = r.number(n["bin_width"], "features.bin_width");
    if (!(f.discretisation.bin_width > 0)) r.fail(n["bin_width"], "'features.bin_width' must be positive");
  }
  if (n["neighbourhood"]) {
    std::string v = r.text(n["neighbourhood"], "features.neighbourhood");
    if (v != "selected" && v != "all") r.fail(n["neighbourhood"], "'features.neighbourhood' must be selected or all");
    f.neighbourhood_selected = v == "selected";
  }
  if (n["cache"]) c.cache = r.boolean(n["cache"], "features.cache");
}

void read_selection(const Reader& r, const YAML::Node& n, SelectionSpec& s) {
  r.keys(n, "selection", {"method", "roi", "brush", "k", "on", "cluster"});
  if (!n["method"]) r.fail(n, "selection needs 'method: roi | brush | kmeans'");
  std::string m = r.text(n["method"], "selection.method");
  if (m == "roi") s.method = SelectionMethod::Roi;
  else if (m == "brush") s.method = SelectionMethod::Brush;
  else if (m == "kmeans") s.method = SelectionMethod::KMeans;
  else r.fail(n["method"], fmt::format("'selection.method' must be roi, brush or kmeans, got '{}'", m));
  if (s.method == SelectionMethod::Roi) {
    if (!n["roi"]) r.fail(n, "selection method roi needs 'roi: {min: [x, y, z], max: [x, y, z]}'");
    const YAML::Node roi = n["roi"];
    r.keys(roi, "selection.roi", {"min", "max", "unit"});
    if (!roi["min"] || !roi["max"]) r.fail(roi, "'selection.roi' needs min and max");
    auto lo = r.numbers(roi["min"], "selection.roi.min", 3), hi = r.numbers(roi["max"], "selection.roi.max", 3);
    for (int a = 0; a < 3; ++a) {
      s.roi.min[a] = lo[a];
      s.roi.max[a] = hi[a];
      if (lo[a] > hi[a]) r.fail(roi, "'selection.roi': min must not exceed max");
    }
    std::string unit = roi["unit"] ? r.text(roi["unit"], "selection.roi.unit") : "voxels";
    if (unit != "voxels" && unit != "mm") r.fail(roi["unit"], "'selection.roi.unit' must be voxels or mm");
    s.roi.millimetres = unit == "mm";
  }
  if (s.method == SelectionMethod::Brush) {
    if (!n["brush"] || n["brush"].size() == 0) r.fail(n, "selection method brush needs 'brush: {<axis>: [low, high], ...}'");
    s.brush = r.ranges(n["brush"], "selection.brush");
  }
  if (n["k"]) s.k = r.integer(n["k"], "selection.k", 1, 64);
  if (n["on"]) s.on = r.axes(n["on"], "selection.on");
  if (n["cluster"]) {
    const YAML::Node c = n["cluster"];
    std::string text = c.IsScalar() ? c.Scalar() : "";
    if (text == "largest") {
      s.cluster_rank = 0;
    } else if (text.rfind("highest:", 0) == 0 || text.rfind("lowest:", 0) == 0) {
      s.cluster_highest = text[0] == 'h';
      s.cluster_axis = r.axis_named(text.substr(text.find(':') + 1), c, "selection.cluster");
      if (!s.on.empty() && std::find(s.on.begin(), s.on.end(), s.cluster_axis) == s.on.end())
        r.fail(c, fmt::format("'selection.cluster': axis '{}' is not one of the clustered axes 'on'", s.cluster_axis));
    } else {
      s.cluster_rank = r.integer(c, "selection.cluster", 0, s.k - 1);
    }
  }
}

ExploreConfig parse_node(const YAML::Node& root, const std::string& name, const std::string& dir) {
  Reader r(name);
  ExploreConfig c;
  c.path = name;
  r.keys(root, "the explore config",
         {"name", "description", "seed", "dataset", "tf1d", "features", "axes", "invert", "ranges", "selection",
          "highlight", "context_opacity", "pcp", "render"});
  c.name = root["name"] ? r.text(root["name"], "name") : std::filesystem::path(name).stem().string();
  if (root["seed"]) c.seed = r.integer(root["seed"], "seed");
  if (root["dataset"]) {
    r.keys(root["dataset"], "dataset", {"phantom"});
    if (root["dataset"]["phantom"]) c.phantom = r.text(root["dataset"]["phantom"], "dataset.phantom");
  }
  if (!root["tf1d"]) r.fail(root, "missing 'tf1d' (the 1D TF whose opacity > 0 selects the voxels to analyse)");
  c.tf1d = read_tf1d(r, root["tf1d"], dir);
  if (root["features"]) read_features(r, root["features"], c);
  c.pcp.axes = root["axes"] ? r.axes(root["axes"], "axes") : feature_columns();
  if (c.pcp.axes.size() < 2) r.fail(root["axes"], "'axes' needs at least two features");
  if (root["invert"]) c.pcp.inverted = r.axes(root["invert"], "invert");
  if (root["ranges"]) c.pcp.ranges = r.ranges(root["ranges"], "ranges");
  if (!root["selection"]) r.fail(root, "missing 'selection' (method roi, brush or kmeans)");
  read_selection(r, root["selection"], c.selection);
  if (root["highlight"]) {
    auto h = r.numbers(root["highlight"], "highlight", 3);
    c.highlight = {float(h[0]), float(h[1]), float(h[2])};
  }
  if (root["context_opacity"]) {
    c.context_opacity = float(r.number(root["context_opacity"], "context_opacity"));
    if (c.context_opacity < 0 || c.context_opacity > 1) r.fail(root["context_opacity"], "'context_opacity' must be in [0, 1]");
  }
  if (root["pcp"]) {
    const YAML::Node p = root["pcp"];
    r.keys(p, "pcp", {"width", "height", "bins"});
    if (p["width"]) c.pcp.width = r.integer(p["width"], "pcp.width", 200, 8000);
    if (p["height"]) c.pcp.height = r.integer(p["height"], "pcp.height", 150, 8000);
    if (p["bins"]) c.pcp.bins = r.integer(p["bins"], "pcp.bins", 2, 1024);
  }
  if (root["render"]) {
    const YAML::Node p = root["render"];
    r.keys(p, "render", {"width", "height", "camera", "backend"});
    if (p["width"]) c.render.width = r.integer(p["width"], "render.width", 16, 8000);
    if (p["height"]) c.render.height = r.integer(p["height"], "render.height", 16, 8000);
    if (p["camera"]) c.render.camera = r.text(p["camera"], "render.camera");
    if (p["backend"]) {
      c.render.backend = r.text(p["backend"], "render.backend");
      if (c.render.backend != "cpu" && c.render.backend != "gl") r.fail(p["backend"], "'render.backend' must be cpu or gl");
    }
  }
  return c;
}

}  // namespace

nlohmann::json ExploreConfig::resolved() const {
  nlohmann::json sel{{"method", selection.method == SelectionMethod::Roi     ? "roi"
                                : selection.method == SelectionMethod::Brush ? "brush"
                                                                             : "kmeans"}};
  if (selection.method == SelectionMethod::Roi)
    sel["roi"] = {{"min", selection.roi.min}, {"max", selection.roi.max}, {"unit", selection.roi.millimetres ? "mm" : "voxels"}};
  if (selection.method == SelectionMethod::Brush) sel["brush"] = selection.brush;
  if (selection.method == SelectionMethod::KMeans) {
    sel["k"] = selection.k;
    sel["on"] = selection.on;
    sel["cluster"] = selection.cluster_axis.empty()
                         ? nlohmann::json(selection.cluster_rank)
                         : nlohmann::json((selection.cluster_highest ? "highest:" : "lowest:") + selection.cluster_axis);
  }
  nlohmann::json opacity = nlohmann::json::array();
  for (const auto& p : tf1d.opacity) opacity.push_back({p.x, p.alpha});
  return {{"name", name},           {"config", path},           {"seed", seed},
          {"phantom", phantom},     {"tf1d_opacity", opacity},  {"features", features.to_json()},
          {"axes", pcp.axes},       {"invert", pcp.inverted},   {"ranges", pcp.ranges},
          {"selection", sel},       {"highlight", highlight},   {"context_opacity", context_opacity},
          {"pcp", {{"width", pcp.width}, {"height", pcp.height}, {"bins", pcp.bins}}},
          {"render", {{"width", render.width}, {"height", render.height}, {"camera", render.camera}, {"backend", render.backend}}}};
}

ExploreConfig parse_explore_config(const std::string& text, const std::string& name, const std::string& dir) {
  const YAML::Node root = Reader(name).parse(text);
  if (!root.IsMap()) throw usage_error(name, "expected a YAML map at the top level");
  return parse_node(root, name, dir);
}

ExploreConfig load_explore_config(const std::string& path) {
  if (is_directory_path(path)) throw usage_error(path, "is a directory, expected an explore config YAML");
  std::ifstream in(path);
  if (!in) throw usage_error(path, "cannot read the explore config");
  std::stringstream s;
  s << in.rdbuf();
  return parse_explore_config(s.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace stenomap::texture
