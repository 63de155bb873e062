#pragma once
// Adaptive growing (§4.2, after Haidacher et al. [18]): per voxel a sphere grows by
// one-voxel hulls, r = 2..r_max, from the voxel and its six neighbours (r = 1). A hull
// is merged into the sphere only if it is normally distributed (Jarque-Bera) and has
// the sphere's mean (Welch's t-test); otherwise, or at r_max, growing stops. The
// outputs are the sphere's mean and standard deviation and the radius reached, "the
// relative size of the local feature" (voxels; Figure 4.3).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "framework/volume/volume.h"

namespace stenomap::texture {

struct GrowingOptions {
  int r_max = 6;                  // voxels
  double alpha_normality = 0.05;  // Jarque-Bera significance level
  double alpha_similarity = 0.05; // Welch's t-test significance level (two-sided)
};

struct LocalStatistics {
  std::vector<float> mean, std;  // of the final sphere
  std::vector<uint8_t> radius;   // 1..r_max
};

// The integer offsets of hull r: r-1 < |d| <= r (Euclidean, voxels); hull 0 is {0}.
std::vector<std::array<int, 3>> hull_offsets(int r);

// Local statistics at each listed voxel index. The spheres read the whole image, or
// only the voxels where `within` is non-zero when it is given (same grid).
LocalStatistics adaptive_growing(const Volume<float>& image, const std::vector<size_t>& voxels,
                                 const GrowingOptions& options, const Volume<uint8_t>* within = nullptr);

}  // namespace stenomap::texture
