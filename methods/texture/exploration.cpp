#include "methods/texture/exploration.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/render/mpr.h"
#include "framework/render/renderer.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"
#include "framework/util/progress.h"
#include "framework/util/results.h"
#include "methods/texture/parallel_coordinates.h"
#include "methods/texture/selection.h"

namespace stenomap::texture {

namespace {

// FNV-1a over the voxel bytes: identifies the volume a cached table was computed on.
std::string volume_digest(const Volume<float>& v) {
  uint64_t h = 1469598103934665603ULL;
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  for (size_t i = 0; i < v.voxels() * sizeof(float); ++i) h = (h ^ p[i]) * 1099511628211ULL;
  return fmt::format("{:016x}", h);
}

nlohmann::json cache_key(const ExploreInput& in, const ExploreConfig& c) {
  nlohmann::json opacity = nlohmann::json::array();
  for (const auto& p : c.tf1d.opacity) opacity.push_back({p.x, p.alpha});
  return {{"features", c.features.to_json()}, {"tf1d_opacity", opacity}, {"volume", volume_digest(in.image)}};
}

FeatureTable features_for(const ExploreInput& in, const ExploreConfig& c, const std::string& dir, nlohmann::json& info) {
  const std::string path = (std::filesystem::path(dir) / "features.sft").string();
  const nlohmann::json key = cache_key(in, c);
  if (c.cache && path_exists(path)) {
    FeatureTable cached = load_feature_table(path);
    if (cached.options == key && cached.geometry.same_grid(in.image.geometry())) {
      info["cached"] = true;
      return cached;
    }
  }
  Volume<uint8_t> mask = tf1d_mask(in.image, c.tf1d);
  FeatureTimings t;
  FeatureTable table = compute_features(in.image, mask, c.features, &t);
  table.options = key;
  save_feature_table(table, path);
  info = {{"cached", false}, {"growing_s", t.growing_s}, {"discretisation_s", t.discretisation_s}, {"glcm_s", t.glcm_s}};
  return table;
}

RowSelection make_selection(const FeatureTable& t, const ExploreConfig& c, nlohmann::json& info) {
  const SelectionSpec& s = c.selection;
  switch (s.method) {
    case SelectionMethod::Roi: {
      auto box = roi_voxel_box(s.roi, t.geometry);
      info["roi_voxels"] = box;
      return select_roi(t, s.roi);
    }
    case SelectionMethod::Brush:
      info["brush"] = s.brush;
      return select_brush(t, s.brush);
    case SelectionMethod::KMeans: {
      std::vector<std::string> axes = s.on.empty() ? c.pcp.axes : s.on;
      Clusters k = kmeans_clusters(t, axes, s.k, uint64_t(c.seed));
      info["k"] = s.k;
      info["on"] = axes;
      int rank = s.cluster_axis.empty() ? s.cluster_rank : cluster_by_centre(k, s.cluster_axis, s.cluster_highest);
      info["cluster"] = rank;
      info["cluster_sizes"] = k.sizes;
      info["cluster_centres"] = k.centres;
      return select_cluster(k, rank);
    }
  }
  return {};
}

// The slice position: the ROI's centre, else the selection's centroid, else the centre.
std::array<int64_t, 3> focus(const FeatureTable& t, const RowSelection& s, const ExploreConfig& c) {
  const Geometry& g = t.geometry;
  if (c.selection.method == SelectionMethod::Roi) {
    auto b = roi_voxel_box(c.selection.roi, g);
    return {(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2};
  }
  std::array<double, 3> sum{0, 0, 0};
  size_t n = 0;
  for (size_t r = 0; r < t.rows(); ++r) {
    if (!s[r]) continue;
    int64_t v = int64_t(t.voxels[r]);
    sum[0] += double(v % g.size[0]);
    sum[1] += double((v / g.size[0]) % g.size[1]);
    sum[2] += double(v / (g.size[0] * g.size[1]));
    ++n;
  }
  if (n == 0) return {-1, -1, -1};
  return {int64_t(sum[0] / n), int64_t(sum[1] / n), int64_t(sum[2] / n)};
}

void write_mpr(const ExploreInput& in, const FeatureTable& t, const RowSelection& s, const Volume<uint8_t>& selection,
               const ExploreConfig& c, const std::string& path) {
  render::MprOptions o;
  o.at = focus(t, s, c);
  auto [lo, hi] = c.tf1d.range();
  o.window = std::max(1e-3, 1.5 * (hi - lo));
  o.level = 0.5 * (lo + hi);
  Volume<float> overlay = selection.like<float>();
  for (size_t i = 0; i < overlay.voxels(); ++i) overlay[i] = selection[i] ? 1.0f : 0.0f;
  o.map = overlay;
  o.map_color = {c.highlight[0], c.highlight[1], c.highlight[2]};
  o.map_opacity = 0.6f;
  if (c.selection.method == SelectionMethod::Roi) o.roi = roi_voxel_box(c.selection.roi, t.geometry);
  render::write_png(render::render_mpr(in.image, o), path);
}

void write_render(const ExploreInput& in, const Volume<uint8_t>& selection, const ExploreConfig& c,
                  const std::string& path) {
  render::ClassificationInputs inputs;
  inputs.selection = selection;
  render::RenderScene scene;
  scene.intensity = in.image;
  scene.tf = c.tf1d;
  scene.strategy = render::make_strategy(
      "multidim",
      {fmt::format("highlight_color={},{},{}", c.highlight[0], c.highlight[1], c.highlight[2]),
       fmt::format("context_opacity={}", c.context_opacity)},
      inputs);
  auto renderer = render::make_renderer(render::parse_backend(c.render.backend));
  renderer->load(scene);
  render::ViewSettings view;
  view.width = c.render.width;
  view.height = c.render.height;
  view.camera = render::Camera::parse(c.render.camera, "render.camera");
  view.background = {1, 1, 1};
  render::write_png(renderer->render(view), path);
}

}  // namespace

Volume<uint8_t> tf1d_mask(const Volume<float>& image, const render::TransferFunction1D& tf) {
  Volume<uint8_t> m = image.like<uint8_t>();
  for (size_t i = 0; i < image.voxels(); ++i) m[i] = tf.evaluate(image[i]).a > 0;
  return m;
}

nlohmann::json run_exploration(const ExploreInput& in, const ExploreConfig& c, const std::string& dir) {
  if (in.truth && !in.truth->geometry().same_grid(in.image.geometry()))
    throw usage_error("truth", "its grid " + in.truth->geometry().describe() + " differs from the volume's " +
                                   in.image.geometry().describe());
  ensure_directory(dir);
  auto path = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  nlohmann::json summary{{"source", in.source}, {"size", in.image.geometry().size}, {"voxels", in.image.voxels()}};

  nlohmann::json feature_info;
  FeatureTable table = features_for(in, c, dir, feature_info);
  summary["features"] = feature_info;
  summary["feature_voxels"] = table.rows();

  nlohmann::json selection_info;
  RowSelection selected = make_selection(table, c, selection_info);
  summary["selection"] = selection_info;
  summary["selected_voxels"] = std::count(selected.begin(), selected.end(), uint8_t(1));

  Volume<uint8_t> selection = selection_volume(table, selected);
  write_volume(selection, path("selection.mha"));
  const auto& brush = c.selection.method == SelectionMethod::Brush ? c.selection.brush
                                                                   : std::map<std::string, std::array<double, 2>>{};
  write_png(draw_parallel_coordinates(table, c.pcp, selected, c.highlight, brush), path("pcp.png"));
  write_mpr(in, table, selected, selection, c, path("mpr.png"));
  write_render(in, selection, c, path("render.png"));

  if (in.truth) {
    summary["dice"] = dice(selection, *in.truth);
    summary["dice_tf1d"] = dice(tf1d_mask(in.image, c.tf1d), *in.truth);
  }
  summary["outputs"] = {"features.sft", "pcp.png", "selection.mha", "mpr.png", "render.png", "summary.json"};
  if (c.write_csv) {
    write_feature_csv(table, path("features.csv"), c.resolved());
    summary["outputs"].push_back("features.csv");
    summary["outputs"].push_back("features.provenance.json");
  }
  write_result_json(path("summary.json"), summary, c.resolved());
  return summary;
}

}  // namespace stenomap::texture
