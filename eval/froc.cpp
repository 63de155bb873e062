#include "eval/froc.h"

#include <algorithm>

#include "eval/optional_json.h"
#include "framework/util/error.h"

namespace stenomap::eval {

FrocPoint froc_point(double threshold, const std::vector<RegionScore>& per_dataset) {
  FrocPoint p;
  p.threshold = threshold;
  p.datasets = static_cast<int64_t>(per_dataset.size());
  for (const RegionScore& s : per_dataset) {
    p.false_positives += s.e_fp;
    p.truth_detected += s.truth_detected();
    p.truth_total += static_cast<int64_t>(s.truth.size());
  }
  if (p.datasets) p.fp_per_dataset = static_cast<double>(p.false_positives) / static_cast<double>(p.datasets);
  if (p.truth_total) p.sensitivity = static_cast<double>(p.truth_detected) / static_cast<double>(p.truth_total);
  return p;
}

std::optional<double> froc_area(const std::vector<FrocPoint>& points, double fp_limit) {
  if (!(fp_limit > 0)) throw usage_error("fp_limit", "the FROC false-positive limit must be > 0");
  std::vector<std::pair<double, double>> steps;  // (fp, sensitivity), ascending fp
  for (const FrocPoint& p : points)
    if (p.sensitivity) steps.emplace_back(p.fp_per_dataset, *p.sensitivity);
  if (steps.empty()) return std::nullopt;
  std::sort(steps.begin(), steps.end());
  // Integrate the running maximum of sensitivity from each step's fp to the next.
  double area = 0, best = 0;
  for (size_t i = 0; i < steps.size() && steps[i].first < fp_limit; ++i) {
    best = std::max(best, steps[i].second);
    const double next = i + 1 < steps.size() ? std::min(steps[i + 1].first, fp_limit) : fp_limit;
    area += best * (next - steps[i].first);
  }
  return area / fp_limit;
}

Froc compute_froc(const std::vector<FrocDataset>& datasets, const std::vector<double>& thresholds,
                  const DetectionOptions& base, double fp_limit) {
  Froc f;
  f.fp_limit = fp_limit;
  for (double t : thresholds) {
    DetectionOptions o = base;
    o.threshold = t;
    std::vector<RegionScore> scores;
    for (const FrocDataset& d : datasets) scores.push_back(score_regions(detect_regions(*d.map, o), *d.truth));
    f.points.push_back(froc_point(t, scores));
  }
  f.area = froc_area(f.points, fp_limit);
  return f;
}

nlohmann::json Froc::to_json() const {
  nlohmann::json pts = nlohmann::json::array();
  for (const FrocPoint& p : points)
    pts.push_back({{"threshold", p.threshold},
                   {"fp_per_dataset", p.fp_per_dataset},
                   {"sensitivity", optional_json(p.sensitivity)},
                   {"false_positives", p.false_positives},
                   {"truth_detected", p.truth_detected},
                   {"truth_total", p.truth_total},
                   {"datasets", p.datasets}});
  return {{"points", pts}, {"fp_limit", fp_limit}, {"area", optional_json(area)}};
}

}  // namespace stenomap::eval
