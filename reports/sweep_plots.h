#pragma once
// The plots of a sweep report:
//   - per swept parameter, each metric (E_FP, E_FN by default) against the parameter's
//     value: a thick line for the mean over datasets and a thin line per dataset. With
//     several axes each point also averages over the other axes' values, as the
//     experiment table does (reports/tables.h).
//   - a FROC curve (FP per dataset against sensitivity) when the sweep has a
//     scoring.threshold axis or the folder holds froc.json.
#include <optional>
#include <string>
#include <vector>

#include "reports/line_plot.h"
#include "reports/sweep_folder.h"

namespace stenomap {

LinePlot parameter_plot(const SweepFolder& folder, const SweptParameter& parameter, const std::vector<std::string>& metrics);

std::optional<LinePlot> froc_plot(const SweepFolder& folder);

}  // namespace stenomap
