#include "eval/region_score.h"

#include <algorithm>

#include "eval/grid_check.h"

namespace stenomap::eval {

RegionScore score_regions(const Detection& detection, const RegionTruth& truth) {
  require_same_grid(detection.geometry, "the map", truth.geometry(), "the truth");
  RegionScore s;
  s.threshold = detection.options.threshold;
  s.dropped_small = detection.dropped_small;
  for (const DetectedRegion& r : detection.regions) s.detected.push_back({r, {}, {}});
  for (size_t k = 0; k < truth.regions().size(); ++k) {
    ScoredTruth t{static_cast<int>(k) + 1, truth.regions()[k], {}};
    for (int d : truth.touching(k, detection)) {
      t.detected_by.push_back(s.detected[d].region.id);
      s.detected[d].matched_truth.push_back(t.id);
      s.detected[d].matched_labels.push_back(t.region.label);
    }
    if (!t.detected()) ++s.e_fn;
    s.truth.push_back(std::move(t));
  }
  for (ScoredDetection& d : s.detected) {
    std::sort(d.matched_labels.begin(), d.matched_labels.end());
    d.matched_labels.erase(std::unique(d.matched_labels.begin(), d.matched_labels.end()), d.matched_labels.end());
    s.e_fp += d.false_positive();
  }
  return s;
}

RegionScore score_regions(const Volume<float>& map, const Volume<uint8_t>& truth, const RegionScoreOptions& o) {
  return score_regions(detect_regions(map, o.detection),
                       RegionTruth(truth, o.tolerance_mm, o.truth_regions, o.detection.connectivity));
}

nlohmann::json RegionScore::to_json() const {
  nlohmann::json det = nlohmann::json::array(), tru = nlohmann::json::array();
  for (const ScoredDetection& d : detected)
    det.push_back({{"id", d.region.id},
                   {"size", d.region.size},
                   {"peak", d.region.peak},
                   {"peak_voxel", d.region.peak_voxel},
                   {"centre_voxel", d.region.centre_voxel},
                   {"centre_mm", d.region.centre_mm},
                   {"matched_truth", d.matched_truth},
                   {"matched_truth_labels", d.matched_labels},
                   {"false_positive", d.false_positive()}});
  for (const ScoredTruth& t : truth)
    tru.push_back({{"id", t.id},
                   {"label", t.region.label},
                   {"size", t.region.size},
                   {"centre_voxel", t.region.centre_voxel},
                   {"centre_mm", t.region.centre_mm},
                   {"detected", t.detected()},
                   {"detected_by", t.detected_by}});
  return {{"threshold", threshold},
          {"E_FP", e_fp},
          {"E_FN", e_fn},
          {"detected_count", detected.size()},
          {"truth_count", truth.size()},
          {"truth_detected", truth_detected()},
          {"dropped_small", dropped_small},
          {"detected_regions", det},
          {"truth_regions", tru}};
}

}  // namespace stenomap::eval
