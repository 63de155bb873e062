#pragma once
// Trilinear interpolation of a volume at a physical point (mm, patient frame): the
// continuous index of the point (origin, spacing and direction applied) clamped to the
// grid, so a point outside takes the nearest edge's value. The lumen cross-sections and
// the curved planar reformations sample through it.
#include <array>

#include "framework/volume/volume.h"

namespace stenomap {

float sample_linear(const Volume<float>& v, const std::array<double, 3>& point_mm);

}  // namespace stenomap
