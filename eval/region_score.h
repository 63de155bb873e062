#pragma once
// Region scoring, eq. (3.15):
//   E_FP = num{(Omega_All - Omega_Manual) ∩ Omega_Auto}   detected regions touching no truth region
//   E_FN = num{Omega_Manual ∩ (Omega_All - Omega_Auto)}   truth regions touched by no detected region
// counted over regions, not voxels. One truth region split into two detections is one
// detected truth region and no false positive; one detection spanning two truth regions
// detects both. See docs/scoring.md.
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/detection.h"
#include "eval/region_truth.h"

namespace stenomap::eval {

struct RegionScoreOptions {
  DetectionOptions detection;
  double tolerance_mm = 0;
  TruthRegionMode truth_regions = TruthRegionMode::Labels;
};

struct ScoredDetection {
  DetectedRegion region;
  std::vector<int> matched_truth;  // ids of the truth regions it touches
  std::vector<int> matched_labels;  // their label values, ascending, without repeats
  bool false_positive() const { return matched_truth.empty(); }
};

struct ScoredTruth {
  int id = 0;  // 1.. in the order of RegionTruth::regions()
  TruthRegion region;
  std::vector<int> detected_by;  // ids of the detected regions touching it
  bool detected() const { return !detected_by.empty(); }
};

struct RegionScore {
  double threshold = 0;
  int64_t e_fp = 0, e_fn = 0;
  int64_t dropped_small = 0;
  std::vector<ScoredDetection> detected;
  std::vector<ScoredTruth> truth;

  int64_t truth_detected() const { return static_cast<int64_t>(truth.size()) - e_fn; }
  // {threshold, E_FP, E_FN, counts, detected_regions: [...], truth_regions: [...]}
  nlohmann::json to_json() const;
};

// The map and truth must share a grid (Detection and RegionTruth were made on it).
RegionScore score_regions(const Detection& detection, const RegionTruth& truth);
RegionScore score_regions(const Volume<float>& map, const Volume<uint8_t>& truth, const RegionScoreOptions& options);

}  // namespace stenomap::eval
