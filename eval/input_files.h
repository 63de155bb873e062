#pragma once
#include <string>

#include "framework/volume/volume.h"

namespace stenomap::eval {

// Reads a [0,1] map: float images as they are, 8-bit images (0..255) dequantised to
// [0,1] (see quantize_unit_interval). A NaN or infinite voxel is a runtime error
// naming the file.
Volume<float> read_unit_map(const std::string& path);

}  // namespace stenomap::eval
