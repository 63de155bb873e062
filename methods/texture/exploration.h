#pragma once
// `stenomap explore` as a library call (§4.4-4.5, Figures 4.9-4.10): the 1D TF selects
// the voxels to analyse, their features are computed (or loaded from the cache), one of
// the three selections is made, and the outputs are written into a folder:
//   features.sft   the feature table (cache; reused while volume, TF and options match)
//   pcp.png        parallel coordinates, selection highlighted
//   selection.mha  the selected voxels as a label volume (1 = selected)
//   mpr.png        axial, coronal, sagittal slices with the selection and the ROI cube
//   render.png     the volume through the `multidim` strategy
//   summary.json   counts, clusters, timings, and Dice against the truth when given
//   features.csv   the table as CSV, when config.write_csv
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "framework/volume/volume.h"
#include "methods/texture/explore_config.h"

namespace stenomap::texture {

struct ExploreInput {
  std::string source;                  // file or phantom name, for the summary
  Volume<float> image;
  std::optional<Volume<uint8_t>> truth;  // non-zero = the region to find
};

// The voxels whose 1D-TF opacity is > 0 (§4.5).
Volume<uint8_t> tf1d_mask(const Volume<float>& image, const render::TransferFunction1D& tf);

// Runs the exploration and returns the summary it wrote to summary.json.
nlohmann::json run_exploration(const ExploreInput& input, const ExploreConfig& config, const std::string& out_dir);

}  // namespace stenomap::texture
