#pragma once
// The state of `stenomap view`, saved as YAML that `stenomap figure` renders as a
// one-panel figure (the 3D pane, exactly) and `stenomap view --state` opens again:
//
//   panel_size: [512, 512]        # the 3D pane, pixels
//   backend: gl
//   panels:
//     - caption: 3D view
//       volume: /data/ct.mha      # the render panel of figure.h / render_panel.h,
//       map: /data/map.mha        # every setting explicit, the TF inline, the strategy's
//       tf: {name: .., colors: [..], opacity: [..]}   # parameters all written out
//       strategy: stenosis
//       set: {delta: 0.3, t_constrict: 0.3, constrict_color: "[0, 0, 1]"}
//       camera: [30, 20, 1]
//       ...
//   view:                         # what only the viewer uses; `stenomap figure` ignores it
//     features: /data/features.sft
//     lesions: /data/lesions.json # `stenomap lesions`: the lesion table
//     crosshair: [32, 32, 32]     # voxel index of the MPR panes
//     window: 800                 # MPR grey values, HU
//     level: 200
//     roi: [10, 10, 10, 40, 40, 40]   # ROI cube, voxel indices inclusive
//     clip_to_roi: false          # the 3D pane's clip box follows the ROI cube
//     follow_crosshair: false     # the 3D camera orbits the crosshair
//     axes: [radius, mean, std]   # parallel coordinates: order,
//     inverted: [radius]          # axes drawn top-down,
//     brush: {std: [10, 60]}      # brushed ranges in feature units
//     selection: brush            # none | roi | brush | kmeans: what selects the voxels
//     kmeans: {k: 4, cluster: 0, seed: 1}
//
// Relative paths start at the working directory, as in `stenomap figure` without --data.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "framework/render/render_panel.h"

namespace stenomap::viewer {

enum class SelectionMode { None, Roi, Brush, KMeans };
const char* to_string(SelectionMode m);

struct ViewState {
  std::string title;                // of the figure `stenomap figure` makes of the state
  render::RenderPanel panel;        // the 3D pane
  std::string backend = "gl";
  std::string features;             // feature table (.sft); "" = none
  std::string lesions;              // lesions.json of `stenomap lesions`; "" = none
  std::array<int64_t, 3> crosshair{-1, -1, -1};  // -1: the centre
  double window = 800, level = 200;
  std::optional<std::array<int64_t, 6>> roi;
  bool clip_to_roi = false, follow_crosshair = false;
  std::vector<std::string> axes, inverted;
  std::map<std::string, std::array<double, 2>> brush;
  SelectionMode selection = SelectionMode::None;
  int k = 4, cluster = 0;
  uint64_t seed = 1;
};

// Errors name the file, the line and the key.
ViewState load_view_state(const std::string& path);
std::string view_state_yaml(const ViewState& state);
// Written atomically.
void save_view_state(const ViewState& state, const std::string& path);

}  // namespace stenomap::viewer
