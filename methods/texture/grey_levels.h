#pragma once
// Grey-level discretisation before the GLCM (§4.3; IBSI reference manual, "Intensity
// discretisation"): levels 0..Ng-1 in 8 bits. The range comes from the ROI voxels;
// voxels outside that range (in a block reaching beyond the ROI) are clamped.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/volume/volume.h"

namespace stenomap::texture {

enum class DiscretisationMode {
  None,       // grey levels used as they are: level = round(x) - round(min)
  BinNumber,  // fixed bin number Ng: level = floor(Ng (x - min) / (max - min)), max -> Ng - 1
  BinSize,    // fixed bin size w:    level = floor((x - min) / w)
};
DiscretisationMode discretisation_mode_from_string(const std::string& s);  // none|bin_number|bin_size
const char* to_string(DiscretisationMode m);

struct Discretisation {
  DiscretisationMode mode = DiscretisationMode::BinNumber;
  int bins = 16;           // for BinNumber
  double bin_width = 1.0;  // for BinSize, image units
};

struct GreyLevels {
  Volume<uint8_t> levels;
  int count = 0;  // Ng
  double min = 0, max = 0;  // the ROI range the levels were derived from
};

// Discretises the whole image with the range of the listed ROI voxels. A usage error
// when the levels would exceed 256 or the ROI is empty.
GreyLevels discretise(const Volume<float>& image, const std::vector<size_t>& roi, const Discretisation& d);

}  // namespace stenomap::texture
