#pragma once
// Binary morphology on uint8 masks (0 = off, non-zero = on).
#include <cstdint>

#include "framework/volume/volume.h"

namespace stenomap {

// Dilation by a (2r+1)^3 cube (chessboard distance <= r voxels), separable, in place.
void dilate_cube(Volume<uint8_t>& mask, int radius);

}  // namespace stenomap
