#pragma once
// Reading the inputs of scoring from image files.
#include <cstdint>
#include <string>

#include "framework/volume/volume.h"

namespace stenomap::eval {

// A [0,1] map: float images as they are, 8-bit images (0..255) dequantised to [0,1]
// (see quantize_unit_interval). A NaN or infinite voxel is a runtime error naming the
// file.
Volume<float> read_unit_map(const std::string& path);

// A label volume (truth regions: uint8_t, segments: uint16_t) in any stored pixel type;
// a voxel that is not a whole number in the type's range is a runtime error naming the
// file (instead of a silent wrap-around when casting).
template <class T>
Volume<T> read_labels(const std::string& path);

extern template Volume<uint8_t> read_labels<uint8_t>(const std::string&);
extern template Volume<uint16_t> read_labels<uint16_t>(const std::string&);

}  // namespace stenomap::eval
