#pragma once
// The config of `stenomap explore` (§4.4): the 1D TF that selects the voxels to analyse
// (§4.5), the feature options, the parallel-coordinates layout and one of the three
// ways of selecting (ROI cube, brushing, k-means). Schema, every key optional but tf1d
// and selection:
//
//   name: brain_tumor_kmeans
//   seed: 1                                  # k-means seed
//   dataset: {phantom: brain_tumor_like}     # used when no <volume> is given
//   tf1d:                                    # or {preset: paraview.json} (path relative to the config)
//     opacity: [[x, alpha], ...]             # piecewise linear; features where alpha > 0
//     colors: [[x, r, g, b], ...]
//   features: {r_max: 6, alpha_normality: 0.05, alpha_similarity: 0.05,
//              discretisation: bin_number, bins: 16, bin_width: 1, aggregation: merged,
//              neighbourhood: selected,      # spheres/blocks use only 1D-TF-selected voxels (or: all)
//              cache: true}
//   axes: [radius, mean, std, energy, contrast, correlation, homogeneity, entropy, idm]
//   invert: [radius]                         # axes drawn top-down
//   ranges: {std: [0, 50]}                   # axis ranges (default: the data's min and max)
//   selection:
//     method: kmeans                         # roi | brush | kmeans
//     roi: {min: [x, y, z], max: [x, y, z], unit: voxels}   # or unit: mm (physical points)
//     brush: {std: [10, 100], entropy: [2.5, 8]}
//     k: 4
//     on: [std, entropy]                     # k-means axes (z-scored; default: all axes)
//     cluster: largest                       # or a rank by size (0 = largest, 1 = next, ...),
//                                            # or highest:<axis> / lowest:<axis> (centre on that axis)
//   highlight: [1, 0, 0]                     # colour of the selection in the plot and rendering
//   context_opacity: 1.0                     # opacity factor for the unselected voxels in render.png
//   pcp: {width: 1400, height: 700, bins: 200}
//   render: {width: 512, height: 512, camera: "30,20,1", backend: cpu}
//
// Errors are usage errors "file:line:col: message".
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/render/transfer_function.h"
#include "methods/texture/features.h"

namespace stenomap::texture {

enum class SelectionMethod { Roi, Brush, KMeans };

struct RoiCube {
  std::array<double, 3> min{0, 0, 0}, max{0, 0, 0};
  bool millimetres = false;
};

struct SelectionSpec {
  SelectionMethod method = SelectionMethod::KMeans;
  RoiCube roi;
  std::map<std::string, std::array<double, 2>> brush;
  int k = 4;
  std::vector<std::string> on;  // k-means axes; empty: all axes
  int cluster_rank = 0;         // 0 = largest
  std::string cluster_axis;     // when set: the cluster whose centre is highest (or lowest) on it
  bool cluster_highest = true;
};

struct PcpLayout {
  int width = 1400, height = 700, bins = 200;
  std::vector<std::string> axes;  // order
  std::vector<std::string> inverted;
  std::map<std::string, std::array<double, 2>> ranges;
};

struct RenderSpec {
  int width = 512, height = 512;
  std::string camera = "30,20,1";
  std::string backend = "cpu";
};

struct ExploreConfig {
  std::string path, name;
  int64_t seed = 1;
  std::string phantom;  // dataset: {phantom: ...}
  render::TransferFunction1D tf1d;
  FeatureOptions features;
  bool cache = true;
  bool write_csv = false;  // features.csv besides features.sft (`--csv`)
  PcpLayout pcp;
  SelectionSpec selection;
  std::array<float, 3> highlight{1, 0, 0};
  float context_opacity = 1.0f;
  RenderSpec render;

  nlohmann::json resolved() const;
};

ExploreConfig load_explore_config(const std::string& path);
ExploreConfig parse_explore_config(const std::string& text, const std::string& name, const std::string& dir = ".");

}  // namespace stenomap::texture
