#pragma once
// The diameter profile of one branch of the lesion files (framework/io/lesion_reading.h):
// lumen diameter and reference against arc length, each lesion shaded with its id,
// degree and minimal lumen diameter (red when significant). `stenomap cpr --profile` and
// the report's lesion section draw it.
#include <nlohmann/json.hpp>

#include "framework/io/lesion_reading.h"
#include "reports/line_plot.h"

namespace stenomap {

LinePlot lesion_profile_plot(const ProfileBranch& b, const nlohmann::json& lesions);

}  // namespace stenomap
