#pragma once
// Chapter 4's feature fields as a library: the statistical features of adaptive
// growing (§4.2) and the adaptive-block GLCM texture features (§4.3) at the voxels a
// 1D TF selects (§4.5), and whole-ROI texture features (the IBSI peer check).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/volume/volume.h"
#include "methods/texture/adaptive_growing.h"
#include "methods/texture/feature_table.h"
#include "methods/texture/glcm.h"
#include "methods/texture/grey_levels.h"

namespace stenomap::texture {

struct FeatureOptions {
  GrowingOptions growing;
  Discretisation discretisation;  // range from the selected voxels
  Aggregation aggregation = Aggregation::Merged;
  // Spheres and blocks use only the selected voxels (true), so that transparent
  // material (air around a head) does not enter a voxel's statistics, or every voxel.
  bool neighbourhood_selected = true;
  nlohmann::json to_json() const;
};

struct FeatureTimings {
  double growing_s = 0, discretisation_s = 0, glcm_s = 0;
};

// The columns of compute_features' table, in order.
const std::vector<std::string>& feature_columns();  // radius, mean, std, energy, ..., idm

// Features at every voxel where mask != 0: radius, mean and std of adaptive growing,
// then the GLCM features of the cube block of half-size `radius` around the voxel
// (pairs with both voxels in the block, the image and, by default, the mask).
FeatureTable compute_features(const Volume<float>& image, const Volume<uint8_t>& mask, const FeatureOptions& options,
                              FeatureTimings* timings = nullptr);

// Texture features of one block per listed voxel, half-size radius[i] (voxels), with
// pairs restricted to `within` when given.
std::vector<TextureFeatures> block_texture(const GreyLevels& levels, const std::vector<size_t>& voxels,
                                           const std::vector<uint8_t>& radius, Aggregation a,
                                           const Volume<uint8_t>* within = nullptr);

// Whole-ROI GLCM features: pairs with both voxels in the mask (IBSI conditions).
TextureFeatures roi_texture(const Volume<float>& image, const Volume<uint8_t>& mask, const Discretisation& d,
                            Aggregation a);

// Linear indices of the non-zero voxels, ascending.
std::vector<size_t> mask_voxels(const Volume<uint8_t>& mask);

}  // namespace stenomap::texture
