#pragma once
// A scripted session of `stenomap view --script actions.yaml`: input replayed frame by
// frame through the same handlers as the mouse, for tests and reproducible demos.
//
//   actions:
//     - set: {delta: 0.3}          # a strategy parameter, or a view key: strategy, step,
//                                  # shading, perspective, camera [az, el, zoom], window,
//                                  # level, clip_to_roi, follow_crosshair, tf (a preset to load)
//     - drag: {pane: 3d, from: [0.5, 0.5], to: [0.7, 0.5], button: left}  # pane fractions
//     - click: {pane: axial, at: [0.5, 0.5], button: left}
//     - scroll: {pane: 3d, at: [0.5, 0.5], clicks: 2}
//     - brush: {axis: std, from: 10, to: 60}          # a left drag along that parallel-
//                                                     # coordinates axis, in feature units
//     - roi: {pane: axial, from: [10, 10], to: [40, 40]}  # a right drag in an MPR pane,
//                                                     # voxel indices along its column and row axes
//     - crosshair: {pane: coronal, at: [20, 30]}      # a left click in an MPR pane, voxel indices
//     - invert: radius                                # a right click on that axis
//     - tf_point: {index: 1, to: [260, 0.6]}          # a left drag of opacity point 1 of the TF
//                                                     # editor to x (HU) and alpha
//     - kmeans: {k: 4, cluster: 0}                    # the k-means button, then a cluster
//     - wait: 10                                      # frames
//     - save_state: out/state.yaml                    # the Save-state button
//     - screenshot: out/shot.png                      # the whole window, once the 3D pane is final
//
// Panes: 3d, axial, coronal, sagittal, pcp. Buttons: left, right, middle. Every action
// but `wait` starts once the 3D pane shows the full-resolution image of the state so far.
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace stenomap::viewer {

struct ScriptAction {
  enum class Kind { Set, Drag, Click, Scroll, Brush, Roi, Crosshair, Invert, TfPoint, KMeans, Wait, SaveState, Screenshot, Lesion };
  Kind kind = Kind::Wait;
  int line = 0;                                            // 1-based line in the script
  std::vector<std::pair<std::string, std::string>> set;    // Set: key, value text
  std::string pane, axis, path;
  std::array<double, 2> from{0, 0}, to{0, 0};              // Drag, Brush (from[0], to[0]), Roi; Click/Crosshair/Scroll: from
  int button = 0;                                          // 0 left, 1 right, 2 middle
  int count = 0;                                           // Scroll clicks, Wait frames, KMeans k, TfPoint index, Lesion row (1-based)
  int cluster = 0;                                         // KMeans
};

struct Script {
  std::string file;
  std::vector<ScriptAction> actions;
  std::string where(const ScriptAction& a) const;  // "file:line"
};

// Errors name the file, the line and the key.
Script load_script(const std::string& path);

}  // namespace stenomap::viewer
