#pragma once
// Reading what a rendering needs from files: the intensity volume (HU) and the stenosis
// map, either as floats in [0,1] or as the 8-bit map (0..255 meaning [0,1]).
#include <string>

#include "framework/volume/volume.h"

namespace stenomap::render {

Volume<float> read_intensity(const std::string& path);
// A runtime error names the file when values leave [0,1] or the grid differs from `like`.
Volume<float> read_unit_map(const std::string& path, const Geometry& like);

}  // namespace stenomap::render
