#pragma once
// Dropping small connected components of a binary mask: tubes are long connected
// structures, while noise passes the line test in scattered specks.
#include <cstdint>

#include "framework/volume/volume.h"

namespace stenomap {

// Removes 26-connected components of `mask` with fewer than `min_voxels` voxels.
void remove_small_components(Volume<uint8_t>& mask, int64_t min_voxels);

}  // namespace stenomap
