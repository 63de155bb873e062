#pragma once
// What `stenomap view` shows, without any window: the loaded volumes and feature table,
// the ViewState, and every edit the panes make (strategy and its declared parameters,
// TF, camera, crosshair, ROI cube, brushes, k-means). The panes call these; tests call
// them directly. Edits that change what the ray caster classifies bump scene_version();
// edits of the selected voxels bump selection_version().
//
// The selected voxels follow the selection mode, set by the last selecting edit:
//   roi     the feature-table rows inside the ROI cube (without a table: the cube's voxels)
//   brush   the rows inside every brushed range
//   kmeans  the rows of one k-means cluster (rank by size, 0 = largest)
//   none    nothing (or, without a table, the selection volume the state names)
#include <memory>
#include <optional>

#include "framework/registry/registry.h"
#include "framework/render/renderer.h"
#include "methods/texture/feature_table.h"
#include "methods/texture/parallel_coordinates.h"
#include "methods/texture/selection.h"
#include "viewer/view_state.h"

namespace stenomap::viewer {

// Up to a million of the volume's values, evenly strided, sorted (for percentiles).
std::vector<float> sorted_sample(const Volume<float>& v);

// A row of the lesion table (lesions.json of `stenomap lesions`).
struct LesionRow {
  int id = 0, branch = 0;
  double degree_percent = 0, length_mm = 0, mld_mm = 0;
  std::string plaque;
  bool significant = false;
  std::array<double, 3> centre_mm{};  // patient frame
  double start_arc_mm = 0, end_arc_mm = 0, centre_arc_mm = 0;  // along its branch
};

class ViewerSession {
 public:
  // Reads the volume, the map, the feature table and a selection named by the state;
  // errors name the file. A state without a TF gets a ramp over the upper half of the
  // intensities (median to 99.5th percentile).
  explicit ViewerSession(ViewState state);

  const ViewState& state() const { return state_; }
  const Volume<float>& intensity() const { return intensity_; }
  const std::optional<Volume<float>>& map() const { return map_; }
  const std::optional<texture::FeatureTable>& features() const { return features_; }

  // --- the 3D view
  std::vector<std::string> strategies() const;  // registered tf plugins
  const PluginInfo& strategy_info() const;
  ParamSet parameters() const;                  // the current strategy's values
  // A usage error (and no change) when the strategy cannot be built, e.g. without a map.
  void set_strategy(const std::string& name);
  // Checked against the strategy's declaration; a usage error names the key.
  void set_parameter(const std::string& key, const std::string& text);
  void set_tf(const render::TransferFunction1D& tf);
  render::ViewSettings& view() { return state_.panel.view; }  // camera, step, shading, background
  const render::ViewSettings& view() const { return state_.panel.view; }
  void set_follow_crosshair(bool on);
  void set_clip_to_roi(bool on);

  // --- the MPR panes
  std::array<int64_t, 3> crosshair() const;     // -1 resolved to the centre
  void set_crosshair(const std::array<int64_t, 3>& voxel);  // clamped to the volume
  void set_window_level(double window, double level);
  void set_roi(const std::array<int64_t, 6>& box);  // clamped, low <= high; selection mode roi
  void clear_roi();

  // --- the lesion table
  const std::vector<LesionRow>& lesions() const { return lesions_; }
  std::optional<size_t> selected_lesion() const { return selected_lesion_; }
  // The centreline of a branch of the lesions' tree (patient mm); empty when the file
  // beside lesions.json does not hold it.
  const std::vector<std::array<double, 3>>& branch_points(int branch) const;
  const std::map<int, std::vector<std::array<double, 3>>>& branches() const { return branch_points_; }
  // Moves the crosshair to the lesion's centre (its nearest voxel) and turns the 3D
  // camera to face it: looking at the lesion from outside the volume, along the line
  // from the volume's centre through the lesion (patient frame). A usage error when
  // there is no such row.
  void select_lesion(size_t index);

  // --- parallel coordinates
  texture::PcpLayout pcp_layout(int width, int height) const;
  std::vector<texture::PcpAxis> pcp_axes() const;
  void brush(const std::string& axis, double lo, double hi);  // selection mode brush
  void clear_brush(const std::string& axis);
  void invert_axis(const std::string& axis);
  void move_axis(size_t from, size_t to);
  void run_kmeans(int k);                         // selection mode kmeans, cluster 0
  void select_cluster(int rank);
  void clear_selection();
  const std::optional<texture::Clusters>& clusters() const { return clusters_; }
  const texture::RowSelection& selected_rows() const { return rows_; }
  const Volume<uint8_t>& selection() const { return selection_; }
  size_t selected_voxels() const { return selected_voxels_; }
  std::array<float, 3> highlight() const;  // multidim's highlight_color, else red

  uint64_t scene_version() const { return scene_version_; }
  uint64_t selection_version() const { return selection_version_; }
  uint64_t pcp_version() const { return pcp_version_; }
  // The scene of the current state, built once per scene_version().
  std::shared_ptr<const render::RenderScene> scene() const;

  // Writes the state and <stem>.selection.mha beside it, which the state's panel names
  // so that `stenomap figure` renders the selection as shown.
  void save(const std::string& path);

 private:
  void update_selection();
  void resolve_strategy_parameters(const std::string& name, const std::vector<std::string>& assignments);
  // Makes `values` the current strategy's parameters (typed), and their text the state's.
  void adopt_parameters(const std::string& name, ParamSet values);
  void apply_links();

  ViewState state_;
  ParamSet parameters_;                                  // the current strategy's
  std::map<std::string, ParamSet> parameters_by_strategy_;  // each strategy's last values
  Volume<float> intensity_;
  std::optional<Volume<float>> map_;
  std::optional<texture::FeatureTable> features_;
  std::vector<LesionRow> lesions_;
  std::map<int, std::vector<std::array<double, 3>>> branch_points_;
  std::optional<size_t> selected_lesion_;
  std::optional<Volume<uint8_t>> loaded_selection_;
  std::optional<texture::Clusters> clusters_;
  texture::RowSelection rows_;
  Volume<uint8_t> selection_;
  size_t selected_voxels_ = 0;
  uint64_t scene_version_ = 1, selection_version_ = 1, pcp_version_ = 1;
  mutable std::shared_ptr<const render::RenderScene> scene_;
  mutable uint64_t scene_built_ = 0;
};

}  // namespace stenomap::viewer
