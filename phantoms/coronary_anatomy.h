#pragma once
// A CCTA-like heart in physical units: a spherical heart (radius 50 mm, 10 mm of
// myocardium at ~100 HU around blood at ~380 HU) in epicardial fat (-100 HU), an
// aorta-like tube (28 mm across, ~430 HU) from which the left main and the right
// coronary leave, chamber-like blobs (left atrial appendage, right atrium) near the
// vessels, and the LM/LAD/D1/D2/LCX/OM1/RCA tree running in the fat 1.2 mm above the
// epicardium, tapering distally (Table 3.2 diameters) with a lumen HU gradient.
// Segments use SCCT numbers: 1-3 RCA, 5 LM, 6-8 LAD, 9 D1, 10 D2, 11 and 13 LCX, 12 OM1.
//
// A view crops the field of view: left (LM, LAD, LCX), right (RCA) or the whole tree;
// vessels leaving the view are cut at its border, as in a cropped scan.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "phantoms/scene.h"

namespace stenomap::phantoms {

enum class CoronaryView { Left, Right, Tree };

// The names spec files use for the views: left_coronary, right_coronary, coronary_tree.
CoronaryView coronary_view_from_name(const std::string& name);  // throws std::out_of_range
const std::vector<std::string>& coronary_view_names();

// `seed` drives the tortuosity of the coronaries only. The grid covers the view's box
// at `spacing`, or `size` voxels centred on it when given (a larger scan, benchmarks).
Scene coronary_scene(CoronaryView view, const std::array<double, 3>& spacing, uint64_t seed,
                     const std::optional<std::array<int64_t, 3>>& size = {});

}  // namespace stenomap::phantoms
