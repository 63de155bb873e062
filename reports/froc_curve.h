#pragma once
// FROC curves of a sweep over the detection threshold, in the definition of
// eval/froc.h: at each threshold T, over the D datasets of a point,
//   FP per dataset  f(T) = sum_d E_FP(d, T) / D
//   sensitivity     s(T) = sum_d truth_detected(d, T) / sum_d truth_count(d)
// (truth regions pooled over the datasets).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/sweep_folder.h"

namespace stenomap {

struct FrocOperatingPoint {
  double threshold = 0, fp_per_dataset = 0, sensitivity = 0;
};

struct FrocCurve {
  std::string label;  // the other swept values it holds fixed, or the file it came from
  std::vector<FrocOperatingPoint> points;  // in threshold order; thresholds without truth regions left out
};

inline const char* const kThresholdParam = "scoring.threshold";

// One curve per combination of the other swept values, from the rows of a sweep with a
// scoring.threshold axis; none without that axis.
std::vector<FrocCurve> froc_curves_from_rows(const SweepFolder& folder);

// The curve in a froc.json ({points: [{threshold, fp_per_dataset, sensitivity}, ...]},
// as eval's Froc::to_json writes it); `path` names the file in errors.
FrocCurve froc_curve_from_json(const nlohmann::json& froc, const std::string& path);

}  // namespace stenomap
