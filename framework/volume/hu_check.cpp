#include "framework/volume/hu_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace stenomap {

std::string hu_warning(const Volume<float>& ct) {
  float lo = std::numeric_limits<float>::infinity();
  for (float v : ct)
    if (std::isfinite(v)) lo = std::min(lo, v);
  if (!(lo < -50.f))
    return fmt::format(
        "the volume does not look like CT in HU (minimum {:g}, no fat or air below -50): apply the rescale "
        "intercept, e.g. `stenomap convert in.mha out.mha --intensity-offset -1024` for unsigned data, or "
        "`stenomap convert` of the DICOM series",
        lo);
  return "";
}

}  // namespace stenomap
