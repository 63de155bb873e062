#pragma once
#include <string>

#include "framework/volume/volume.h"

namespace stenomap::eval {

// A runtime error naming both inputs when `other` is not on the grid of `reference`
// (size, spacing, origin, direction).
void require_same_grid(const Geometry& reference, const std::string& reference_name, const Geometry& other,
                       const std::string& other_name);

}  // namespace stenomap::eval
