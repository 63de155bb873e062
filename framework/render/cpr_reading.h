#pragma once
// The CPR reading montage of the lesion files (framework/io/lesion_reading.h), as
// `stenomap cpr` writes it and a figure panel of kind cpr shows it: one column per
// branch, its straightened CPR (framework/render/cpr.h) with each lesion's extent ticked
// on both edges, and beside each lesion three cross-sections (2 mm before it, its
// centre, 2 mm after it; "ref" on the reference ones) and its label (id, degree, plaque).
#include <vector>

#include "framework/io/lesion_reading.h"
#include "framework/render/cpr.h"

namespace stenomap::render {

// The branches' ids of `reading` named by `which` ("all" or one id); a usage error names
// `what` when none is.
std::vector<int> chosen_branches(const LesionReading& reading, const std::string& which, const std::string& what);

Image render_cpr_montage(const Volume<float>& volume, const LesionReading& reading, const std::vector<int>& ids,
                         const CprOptions& o);

}  // namespace stenomap::render
