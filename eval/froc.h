#pragma once
// FROC analysis over the detection threshold: at each threshold T, over D datasets,
//   FP per dataset  f(T) = sum_d E_FP(d, T) / D
//   sensitivity     s(T) = sum_d detected truth regions(d, T) / sum_d truth regions(d)
// (truth regions pooled over the datasets, as in lesion-level FROC).
//
// Area: the curve is the best sensitivity reachable at a false-positive rate,
//   S(f) = max{ s(T) : f(T) <= f }   (0 where no threshold reaches f),
// a non-decreasing step function through the measured operating points (no
// interpolation between them), and
//   area = (1 / f_max) * integral_0^{f_max} S(f) df,
// normalised by the stated FP limit f_max so that it lies in [0, 1]; 1 means every
// truth region is found with no false positive.
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/region_score.h"

namespace stenomap::eval {

struct FrocPoint {
  double threshold = 0;
  int64_t false_positives = 0, truth_detected = 0, truth_total = 0;
  int64_t datasets = 0;
  double fp_per_dataset = 0;
  std::optional<double> sensitivity;  // undefined when there are no truth regions
};

struct Froc {
  std::vector<FrocPoint> points;  // in the order of the thresholds given
  double fp_limit = 0;
  std::optional<double> area;
  nlohmann::json to_json() const;
};

// One operating point from the scores of every dataset at one threshold.
FrocPoint froc_point(double threshold, const std::vector<RegionScore>& per_dataset);
// The normalised area under S(f) up to fp_limit (> 0); none when no point has a sensitivity.
std::optional<double> froc_area(const std::vector<FrocPoint>& points, double fp_limit);

struct FrocDataset {
  const Volume<float>* map;
  const RegionTruth* truth;
};

// Scores every dataset at every threshold (base.threshold is replaced).
Froc compute_froc(const std::vector<FrocDataset>& datasets, const std::vector<double>& thresholds,
                  const DetectionOptions& base, double fp_limit);

}  // namespace stenomap::eval
