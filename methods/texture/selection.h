#pragma once
// The three ways of §4.4 to select rows of a feature table: an ROI cube in the volume,
// brushing ranges on feature axes, and k-means clustering (Figure 4.8). A selection is
// one flag per table row.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "framework/volume/volume.h"
#include "methods/texture/explore_config.h"
#include "methods/texture/feature_table.h"

namespace stenomap::texture {

using RowSelection = std::vector<uint8_t>;  // 1 = selected

// The cube in voxel indices (inclusive), converted from mm through the geometry when
// the cube is physical, and clipped to the volume.
std::array<int64_t, 6> roi_voxel_box(const RoiCube& roi, const Geometry& g);
RowSelection select_roi(const FeatureTable& t, const RoiCube& roi);
// Rows with every brushed axis inside its [low, high].
RowSelection select_brush(const FeatureTable& t, const std::map<std::string, std::array<double, 2>>& brush);

struct Clusters {
  std::vector<int> rank;                     // per row: cluster rank by size, 0 = largest
  std::vector<size_t> sizes;                 // by rank
  std::vector<std::vector<double>> centres;  // by rank, in the features' units, over `axes`
  std::vector<std::string> axes;
};
// k-means (OpenCV, k-means++ seeding from `seed`, 3 attempts) on the z-scored axes.
Clusters kmeans_clusters(const FeatureTable& t, const std::vector<std::string>& axes, int k, uint64_t seed);
RowSelection select_cluster(const Clusters& c, int rank);
// The rank of the cluster whose centre is highest (or lowest) on `axis`, one of c.axes.
int cluster_by_centre(const Clusters& c, const std::string& axis, bool highest);

// The selected rows as a label volume on the table's grid (1 = selected).
Volume<uint8_t> selection_volume(const FeatureTable& t, const RowSelection& s);

// Dice = 2 |A and B| / (|A| + |B|) of the non-zero voxels; 1 when both are empty.
double dice(const Volume<uint8_t>& a, const Volume<uint8_t>& b);

}  // namespace stenomap::texture
