#include "viewer/viewer_session.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numbers>

#include "framework/io/image_io.h"
#include "framework/io/lesion_reading.h"
#include "framework/render/classification.h"
#include "framework/render/scene_inputs.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"

namespace stenomap::viewer {
namespace {

std::array<int64_t, 3> clamp_voxel(const Geometry& g, std::array<int64_t, 3> v) {
  for (int a = 0; a < 3; ++a) v[a] = std::clamp<int64_t>(v[a], 0, g.size[a] - 1);
  return v;
}

// A ramp from the median to the 99.5th percentile, dark red to white, when no TF is given.
render::TransferFunction1D default_tf(const Volume<float>& v) {
  const std::vector<float> sample = sorted_sample(v);
  double lo = sample[sample.size() / 2], hi = sample[size_t(0.995 * double(sample.size() - 1))];
  if (!(hi > lo)) hi = lo + 1;
  render::TransferFunction1D tf;
  tf.name = "default ramp";
  tf.colors = {{lo, 0.55f, 0.1f, 0.05f}, {hi, 1.0f, 0.95f, 0.85f}};
  tf.opacity = {{lo, 0.0f}, {hi, 0.6f}};
  return tf;
}

}  // namespace

std::vector<float> sorted_sample(const Volume<float>& v) {
  std::vector<float> sample;
  const size_t stride = std::max<size_t>(1, v.voxels() / 1000000);
  for (size_t i = 0; i < v.voxels(); i += stride) sample.push_back(v[i]);
  std::sort(sample.begin(), sample.end());
  return sample;
}

ViewerSession::ViewerSession(ViewState state) : state_(std::move(state)) {
  const render::RenderPanel& p = state_.panel;
  intensity_ = p.volume_is_map ? render::read_unit_map(p.volume, read_header(p.volume).geometry) : render::read_intensity(p.volume);
  const Geometry& g = intensity_.geometry();
  if (state_.panel.tf.colors.empty()) state_.panel.tf = default_tf(intensity_);
  if (!p.map.empty()) map_ = render::read_unit_map(p.map, g);
  if (!state_.features.empty()) {
    features_ = texture::load_feature_table(state_.features);
    if (features_->geometry.size != g.size)
      throw usage_error(state_.features, fmt::format("the feature table is of a {} volume, the volume is {}",
                                                     features_->geometry.describe(), g.describe()));
    if (state_.axes.empty()) state_.axes = features_->columns;
    for (const auto& a : state_.axes) features_->column_index(a);
    for (const auto& a : state_.inverted) features_->column_index(a);
    for (const auto& [a, range] : state_.brush) features_->column_index(a);
  } else if (state_.selection == SelectionMode::Brush || state_.selection == SelectionMode::KMeans) {
    throw usage_error("view.selection", fmt::format("selection {} needs a feature table (--features)", to_string(state_.selection)));
  }
  if (!state_.lesions.empty()) {
    // Lesions outside the volume (another scan's file) are refused, not shown off-grid.
    const LesionReading reading = read_lesion_files(state_.lesions);
    for (const ProfileBranch& b : reading.branches) branch_points_[b.id] = b.points_mm;
    for (const auto& l : reading.lesions) {
      LesionRow row;
      row.id = l.value("id", 0), row.branch = l.value("branch", 0);
      row.degree_percent = l.value("degree_percent", 0.0), row.length_mm = l.value("length_mm", 0.0);
      row.mld_mm = l.value("mld_mm", 0.0);
      row.plaque = l.value("plaque", std::string());
      row.significant = l.value("significant", false);
      row.centre_mm = l.value("centre_mm", std::array<double, 3>{});
      row.start_arc_mm = l.value("start_arc_mm", 0.0), row.end_arc_mm = l.value("end_arc_mm", 0.0);
      row.centre_arc_mm = l.value("centre_arc_mm", 0.5 * (row.start_arc_mm + row.end_arc_mm));
      const auto c = g.to_index(row.centre_mm);
      for (int a = 0; a < 3; ++a)
        if (!(c[a] >= -0.5 && c[a] <= double(g.size[a]) - 0.5))
          throw usage_error(state_.lesions, fmt::format("lesion {} lies outside the volume ({}): lesions of another scan?",
                                                        row.id, g.describe()));
      lesions_.push_back(row);
    }
  }
  if (!p.selection.empty() && path_exists(p.selection)) {
    loaded_selection_ = read_volume<uint8_t>(p.selection);
    if (loaded_selection_->geometry().size != g.size)
      throw usage_error(p.selection, "expected a selection on the volume's grid");
  }
  for (int a = 0; a < 3; ++a)
    if (state_.crosshair[a] == -1) state_.crosshair[a] = g.size[a] / 2;
  state_.crosshair = clamp_voxel(g, state_.crosshair);
  if (state_.roi) {
    SelectionMode mode = state_.selection;  // set_roi makes the cube the selection
    set_roi(*state_.roi);
    state_.selection = mode;
  }
  resolve_strategy_parameters(p.strategy, p.assignments());
  if (state_.selection == SelectionMode::KMeans) {
    int cluster = state_.cluster;
    run_kmeans(state_.k);
    select_cluster(cluster);
  }
  update_selection();
  apply_links();
  scene();  // the strategy is built now, so that one that cannot be is refused at the start
}

// ---- the 3D view

std::vector<std::string> ViewerSession::strategies() const { return Registry::instance().names(PluginKind::TransferFunction); }

const PluginInfo& ViewerSession::strategy_info() const {
  return Registry::instance().get(PluginKind::TransferFunction, state_.panel.strategy);
}

ParamSet ViewerSession::parameters() const { return parameters_; }

void ViewerSession::resolve_strategy_parameters(const std::string& name, const std::vector<std::string>& assignments) {
  adopt_parameters(name, Registry::instance().resolve(PluginKind::TransferFunction, name, assignments));
}

void ViewerSession::adopt_parameters(const std::string& name, ParamSet values) {
  state_.panel.strategy = name;
  state_.panel.set.clear();
  for (const auto& [key, value] : values.values()) state_.panel.set.emplace_back(key, format_param(value));
  parameters_by_strategy_[name] = values;
  parameters_ = std::move(values);
  ++scene_version_;
}

void ViewerSession::set_strategy(const std::string& name) {
  if (name == state_.panel.strategy) return;
  Registry::instance().get(PluginKind::TransferFunction, name);  // an unknown name names the closest
  ParamSet values;
  if (auto it = parameters_by_strategy_.find(name); it != parameters_by_strategy_.end()) values = it->second;
  else values = Registry::instance().resolve(PluginKind::TransferFunction, name, {});
  std::vector<std::string> assignments;
  for (const auto& [k, v] : values.values()) assignments.push_back(k + "=" + format_param(v));
  render::ClassificationInputs inputs;
  inputs.stenosis_map = map_;
  inputs.selection = selection_;
  render::make_strategy(name, assignments, inputs);  // throws when it cannot be built
  adopt_parameters(name, std::move(values));
}

void ViewerSession::set_parameter(const std::string& key, const std::string& text) {
  ParamSet next = parameters_;
  try {
    next.set_text(key, text);
  } catch (const ParamProblem& e) {
    throw usage_error("--set " + e.key, e.message);
  }
  adopt_parameters(state_.panel.strategy, std::move(next));
}

void ViewerSession::set_tf(const render::TransferFunction1D& tf) {
  state_.panel.tf = tf;
  ++scene_version_;
}

void ViewerSession::set_follow_crosshair(bool on) {
  state_.follow_crosshair = on;
  apply_links();
}

void ViewerSession::set_clip_to_roi(bool on) {
  state_.clip_to_roi = on;
  if (!on) state_.panel.view.clip = {};
  apply_links();
}

// The links are written into the panel, so that the saved state renders as shown.
void ViewerSession::apply_links() {
  const Geometry& g = intensity_.geometry();
  if (state_.follow_crosshair) {
    std::array<double, 3> mm;
    for (int a = 0; a < 3; ++a) mm[a] = (double(state_.crosshair[a]) + 0.5) * g.spacing[a];
    state_.panel.view.camera.look_at = mm;
  }
  if (state_.clip_to_roi && state_.roi) {
    const auto& r = *state_.roi;
    for (int a = 0; a < 3; ++a) {
      state_.panel.view.clip.lo[a] = float(double(r[a]) / double(g.size[a]));
      state_.panel.view.clip.hi[a] = float(double(r[a + 3] + 1) / double(g.size[a]));
    }
  }
}

// ---- the lesion table

const std::vector<std::array<double, 3>>& ViewerSession::branch_points(int branch) const {
  static const std::vector<std::array<double, 3>> none;
  const auto it = branch_points_.find(branch);
  return it == branch_points_.end() ? none : it->second;
}

void ViewerSession::select_lesion(size_t index) {
  if (index >= lesions_.size())
    throw usage_error("lesion", fmt::format("no lesion row {} (the table has {})", index + 1, lesions_.size()));
  const LesionRow& l = lesions_[index];
  const Geometry& g = intensity_.geometry();
  const auto c = g.to_index(l.centre_mm);
  std::array<int64_t, 3> voxel;
  for (int a = 0; a < 3; ++a) voxel[a] = std::llround(c[a]);
  state_.crosshair = clamp_voxel(g, voxel);
  // forward = (-sin az cos el, cos az cos el, -sin el) (camera.cpp) = -d, with d the unit
  // vector from the volume's centre to the lesion: the eye lies beyond the lesion.
  std::array<double, 3> mid_index;
  for (int a = 0; a < 3; ++a) mid_index[a] = 0.5 * double(g.size[a] - 1);
  const auto mid = g.to_physical(mid_index);
  std::array<double, 3> d{l.centre_mm[0] - mid[0], l.centre_mm[1] - mid[1], l.centre_mm[2] - mid[2]};
  const double n = std::hypot(d[0], d[1], d[2]);
  render::Camera& cam = state_.panel.view.camera;
  if (n > 1e-6) {
    for (double& v : d) v /= n;
    cam.elevation_deg = std::asin(std::clamp(d[2], -1.0, 1.0)) * 180 / std::numbers::pi;
    cam.azimuth_deg = std::atan2(d[0], -d[1]) * 180 / std::numbers::pi;
  }
  std::array<double, 3> mm;  // the look-at point, in the volume frame
  for (int a = 0; a < 3; ++a) mm[a] = (c[a] + 0.5) * g.spacing[a];
  cam.look_at = mm;
  selected_lesion_ = index;
  apply_links();
}

// ---- the MPR panes

std::array<int64_t, 3> ViewerSession::crosshair() const { return state_.crosshair; }

void ViewerSession::set_crosshair(const std::array<int64_t, 3>& voxel) {
  state_.crosshair = clamp_voxel(intensity_.geometry(), voxel);
  apply_links();
}

void ViewerSession::set_window_level(double window, double level) {
  state_.window = std::max(1.0, window);
  state_.level = level;
}

void ViewerSession::set_roi(const std::array<int64_t, 6>& box) {
  const Geometry& g = intensity_.geometry();
  std::array<int64_t, 6> r;
  for (int a = 0; a < 3; ++a) {
    int64_t lo = std::clamp<int64_t>(std::min(box[a], box[a + 3]), 0, g.size[a] - 1);
    int64_t hi = std::clamp<int64_t>(std::max(box[a], box[a + 3]), 0, g.size[a] - 1);
    r[a] = lo;
    r[a + 3] = hi;
  }
  state_.roi = r;
  state_.selection = SelectionMode::Roi;
  update_selection();
  apply_links();
}

void ViewerSession::clear_roi() {
  state_.roi.reset();
  if (state_.selection == SelectionMode::Roi) state_.selection = SelectionMode::None;
  if (state_.clip_to_roi) state_.panel.view.clip = {};
  update_selection();
}

// ---- parallel coordinates

texture::PcpLayout ViewerSession::pcp_layout(int width, int height) const {
  texture::PcpLayout l;
  l.width = width;
  l.height = height;
  l.bins = std::max(16, std::min(200, height / 2));
  l.axes = state_.axes;
  l.inverted = state_.inverted;
  return l;
}

std::vector<texture::PcpAxis> ViewerSession::pcp_axes() const {
  if (!features_) return {};
  return texture::pcp_axes(*features_, pcp_layout(100, 100));
}

void ViewerSession::brush(const std::string& axis, double lo, double hi) {
  if (!features_) throw usage_error("brush", "brushing needs a feature table (--features)");
  features_->column_index(axis);
  state_.brush[axis] = {std::min(lo, hi), std::max(lo, hi)};
  state_.selection = SelectionMode::Brush;
  ++pcp_version_;
  update_selection();
}

void ViewerSession::clear_brush(const std::string& axis) {
  if (!state_.brush.erase(axis)) return;
  ++pcp_version_;
  update_selection();
}

void ViewerSession::invert_axis(const std::string& axis) {
  auto& inv = state_.inverted;
  if (auto it = std::find(inv.begin(), inv.end(), axis); it != inv.end()) inv.erase(it);
  else inv.push_back(axis);
  ++pcp_version_;
}

void ViewerSession::move_axis(size_t from, size_t to) {
  auto& axes = state_.axes;
  if (from >= axes.size() || to >= axes.size() || from == to) return;
  std::string name = axes[from];
  axes.erase(axes.begin() + long(from));
  axes.insert(axes.begin() + long(to), name);
  ++pcp_version_;
}

void ViewerSession::run_kmeans(int k) {
  if (!features_) throw usage_error("kmeans", "k-means needs a feature table (--features)");
  if (k < 2 || k > 16) throw usage_error("kmeans.k", fmt::format("expected k between 2 and 16, found {}", k));
  clusters_ = texture::kmeans_clusters(*features_, state_.axes, k, state_.seed);
  state_.k = k;
  state_.cluster = 0;
  state_.selection = SelectionMode::KMeans;
  ++pcp_version_;
  update_selection();
}

void ViewerSession::select_cluster(int rank) {
  if (!clusters_) throw usage_error("kmeans.cluster", "run k-means first");
  state_.cluster = std::clamp(rank, 0, int(clusters_->sizes.size()) - 1);
  state_.selection = SelectionMode::KMeans;
  ++pcp_version_;
  update_selection();
}

void ViewerSession::clear_selection() {
  state_.selection = SelectionMode::None;
  state_.brush.clear();
  loaded_selection_.reset();
  ++pcp_version_;
  update_selection();
}

std::array<float, 3> ViewerSession::highlight() const {
  for (const auto& spec : strategy_info().params)
    if (spec.name == "highlight_color") {
      const ParamSet values = parameters();
      const auto& c = values.get_floats("highlight_color");
      return {float(c[0]), float(c[1]), float(c[2])};
    }
  return {1, 0, 0};
}

void ViewerSession::update_selection() {
  if (features_) {
    const texture::FeatureTable& t = *features_;
    rows_.assign(t.rows(), 0);
    if (state_.selection == SelectionMode::Roi && state_.roi) {
      texture::RoiCube cube;
      for (int a = 0; a < 3; ++a) cube.min[a] = double((*state_.roi)[a]), cube.max[a] = double((*state_.roi)[a + 3]);
      rows_ = texture::select_roi(t, cube);
    } else if (state_.selection == SelectionMode::Brush && !state_.brush.empty()) {
      rows_ = texture::select_brush(t, state_.brush);
    } else if (state_.selection == SelectionMode::KMeans && clusters_) {
      rows_ = texture::select_cluster(*clusters_, state_.cluster);
    } else if (state_.selection == SelectionMode::None && loaded_selection_) {  // a state's selection file
      for (size_t r = 0; r < t.rows(); ++r) rows_[r] = (*loaded_selection_)[t.voxels[r]] != 0;
    }
    selection_ = texture::selection_volume(t, rows_);
  } else {
    selection_ = intensity_.like<uint8_t>();
    if (state_.selection == SelectionMode::Roi && state_.roi) {
      const auto& r = *state_.roi;
      for (int64_t z = r[2]; z <= r[5]; ++z)
        for (int64_t y = r[1]; y <= r[4]; ++y)
          for (int64_t x = r[0]; x <= r[3]; ++x) selection_(x, y, z) = 1;
    } else if (state_.selection == SelectionMode::None && loaded_selection_) {
      std::copy(loaded_selection_->begin(), loaded_selection_->end(), selection_.begin());
    }
  }
  selected_voxels_ = size_t(std::count_if(selection_.begin(), selection_.end(), [](uint8_t v) { return v != 0; }));
  ++selection_version_;
  const auto& inputs = strategy_info().inputs;
  if (std::find(inputs.begin(), inputs.end(), "selection") != inputs.end()) ++scene_version_;
}

std::shared_ptr<const render::RenderScene> ViewerSession::scene() const {
  if (scene_ && scene_built_ == scene_version_) return scene_;
  auto scene = std::make_shared<render::RenderScene>();
  scene->intensity = intensity_;
  scene->tf = state_.panel.tf;
  render::ClassificationInputs inputs;
  inputs.stenosis_map = map_;
  inputs.selection = selection_;
  scene->strategy = render::make_strategy(state_.panel.strategy, state_.panel.assignments(), inputs);
  scene_ = scene;
  scene_built_ = scene_version_;
  return scene_;
}

void ViewerSession::save(const std::string& path) {
  namespace fs = std::filesystem;
  ViewState saved = state_;
  // Written even when empty: a strategy such as multidim needs the volume to exist.
  fs::path p = fs::absolute(path);
  saved.panel.selection = (p.parent_path() / (p.stem().string() + ".selection.mha")).string();
  write_volume(selection_, saved.panel.selection);
  save_view_state(saved, path);
}

}  // namespace stenomap::viewer
