#pragma once
// The intensity model of a CCTA volume in HU, estimated from the volume itself:
//   tissue_hu   the epicardial fat the coronaries run in: the histogram mode in
//               [tissue_lo_hu, tissue_hi_hu];
//   lumen_hu    contrast-enhanced blood: the histogram mode in [lumen_lo_hu, 1000];
//   lumen threshold = tissue + fraction (lumen - tissue)   (half-maximum for 0.5);
//   calcium threshold = lumen + calcium_factor (lumen - tissue): brighter than blood is
//               calcium, not lumen (it follows the contrast level of the scan).
// Local levels along a vessel are measured later (cross_section.h); these global ones
// segment the lumen for the centrelines.
#include <string>

#include "framework/volume/volume.h"

namespace stenomap {

struct IntensityModelParams {
  double tissue_lo_hu, tissue_hi_hu, lumen_lo_hu;
  double threshold_fraction, calcium_factor;
};

struct IntensityModel {
  double tissue_hu = 0, lumen_hu = 0;
  double threshold_hu = 0, calcium_hu = 0;
  bool lumen_found = false;  // false: no contrast-enhanced mode (no vessels to find)
  std::string note;          // why, when not found
};

IntensityModel estimate_intensity_model(const Volume<float>& ct, const IntensityModelParams& p);

// The calcium threshold for local levels (the same rule as the model's).
inline double calcium_threshold(double tissue_hu, double lumen_hu, double factor) {
  return lumen_hu + factor * (lumen_hu - tissue_hu);
}

}  // namespace stenomap
