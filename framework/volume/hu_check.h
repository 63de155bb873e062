#pragma once
// Whether a volume can be CT in Hounsfield units: CT of a body holds fat (-100) and air
// (-1000), so a volume whose minimum is not below -50 HU is not in HU (unsigned data
// without its rescale intercept: min 0, soft tissue near 1000). `stenomap map`, `lesions`
// and `sweep` print the warning, in one line, and go on.
#include <string>

#include "framework/volume/volume.h"

namespace stenomap {

// Empty when the volume can be HU; otherwise the one-line warning, naming the fix.
std::string hu_warning(const Volume<float>& ct);

}  // namespace stenomap
