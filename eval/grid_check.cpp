#include "eval/grid_check.h"

#include <fmt/format.h>

#include "framework/util/error.h"

namespace stenomap::eval {

void require_same_grid(const Geometry& reference, const std::string& reference_name, const Geometry& other,
                       const std::string& other_name) {
  if (other.same_grid(reference)) return;
  throw runtime_error(other_name, fmt::format("its grid ({}, origin {:g} {:g} {:g}) does not match the grid of {} ({}, origin {:g} {:g} {:g})",
                                              other.describe(), other.origin[0], other.origin[1], other.origin[2],
                                              reference_name, reference.describe(), reference.origin[0],
                                              reference.origin[1], reference.origin[2]));
}

}  // namespace stenomap::eval
