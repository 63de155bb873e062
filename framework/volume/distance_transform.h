#pragma once
// Exact Euclidean distance transform of a binary mask, in mm with the spacing honoured
// (Felzenszwalb and Huttenlocher 2012: separable lower envelopes of parabolas, one pass
// per axis). For every voxel, the distance to the nearest voxel where `mask` is 0;
// voxels off the mask get 0. Outside the grid counts as "on" (a structure cut by the
// border is not thinned by it), so a mask that is on everywhere gives +inf.
#include <cstdint>

#include "framework/volume/volume.h"

namespace stenomap {

Volume<float> distance_to_background_mm(const Volume<uint8_t>& mask);

// Distance (mm) from every voxel to the nearest voxel where `mask` is on (0 on the mask;
// +inf everywhere when the mask is empty).
Volume<float> distance_to_mask_mm(const Volume<uint8_t>& mask);

}  // namespace stenomap
