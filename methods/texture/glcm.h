#pragma once
// 3-D grey-level co-occurrence matrices (§4.3, Eq. 4.1) over the 13 unique directions
// at distance 1 (Chebyshev), symmetric, and the features of Table 4.1 plus the inverse
// difference moment, with the IBSI definitions (log base 2, entropy with its minus sign).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/volume/volume.h"

namespace stenomap::texture {

constexpr int kGlcmDirections = 13;
const std::array<std::array<int, 3>, kGlcmDirections>& glcm_directions();

// Averaged: features of each directional matrix, then their mean over the directions
// with pairs. Merged: the 13 matrices summed, features computed once.
enum class Aggregation { Averaged, Merged };
Aggregation aggregation_from_string(const std::string& s);  // averaged|merged
const char* to_string(Aggregation a);

// Ordered pair counts c[d][a][b] (level a at u, b at u + direction d); the symmetric
// GLCM is c + c^T. With one matrix (merged) every direction counts into matrix 0.
// Reused between voxels so that nothing is allocated per voxel.
struct GlcmCounts {
  int levels = 0;
  int matrices = 0;
  std::vector<uint32_t> counts;
  void reset(int levels, Aggregation a);
  uint32_t* matrix(int d) { return counts.data() + size_t(matrices == 1 ? 0 : d) * levels * levels; }
  const uint32_t* matrix(int d) const { return counts.data() + size_t(matrices == 1 ? 0 : d) * levels * levels; }
};

struct Box {
  std::array<int64_t, 3> lo, hi;  // inclusive voxel bounds
};

// Pairs with both voxels in the box (Eq. 4.1 on a block), and in `within` when given.
void count_box_pairs(const Volume<uint8_t>& levels, const Box& box, GlcmCounts& c,
                     const Volume<uint8_t>* within = nullptr);
// Adds `sign` (+1 or -1) for every pair of the box (and `within`) that has a voxel in
// the plane x = plane_x, which must be the box's first or last x. Sliding a block by one
// voxel in x is removing its first plane, then adding the new block's last plane.
void count_plane_pairs(const Volume<uint8_t>& levels, const Box& box, int64_t plane_x, int sign, GlcmCounts& c,
                       const Volume<uint8_t>* within = nullptr);

// Pairs with both voxels in the mask (non-zero), over the whole volume (IBSI ROI).
inline Box whole_volume(const Volume<uint8_t>& v) { return {{0, 0, 0}, {v.nx() - 1, v.ny() - 1, v.nz() - 1}}; }
inline void count_mask_pairs(const Volume<uint8_t>& levels, const Volume<uint8_t>& mask, GlcmCounts& c) {
  count_box_pairs(levels, whole_volume(levels), c, &mask);
}

struct TextureFeatures {
  double energy = 0, contrast = 0, correlation = 0, homogeneity = 0, entropy = 0, idm = 0;
};
// The feature names in the order of TextureFeatures, as written to JSON and tables.
const std::array<const char*, 6>& texture_feature_names();
std::array<double, 6> as_array(const TextureFeatures& f);

// Table 4.1 with P = (c + c^T) / N and i, j the grey levels, mu and sigma of the marginal:
//   energy = sum P^2, contrast = sum (i-j)^2 P, correlation = sum (i-mu)(j-mu) P / sigma^2
//   (1 when sigma = 0), homogeneity = sum P / (1 + |i-j|), idm = sum P / (1 + (i-j)^2),
//   entropy = -sum P log2 P.
TextureFeatures glcm_features(const GlcmCounts& c, Aggregation a);

}  // namespace stenomap::texture
