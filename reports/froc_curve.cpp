#include "reports/froc_curve.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "framework/util/error.h"

namespace stenomap {

namespace {

double number_or_zero(const nlohmann::json& row, const char* key) {
  return row.contains(key) && row[key].is_number() ? row[key].get<double>() : 0.0;
}

// "T_noise=0.0035, vessel_window=11": the swept values other than the threshold.
std::string other_values(const nlohmann::json& row, const std::vector<SweptParameter>& swept) {
  std::string label;
  for (const auto& s : swept)
    if (s.param != kThresholdParam && row.contains(s.param))
      label += fmt::format("{}{}={}", label.empty() ? "" : ", ", s.param, row[s.param].dump());
  return label;
}

struct Sums {
  double false_positives = 0, detected = 0, truth = 0;
  int datasets = 0;
};

}  // namespace

std::vector<FrocCurve> froc_curves_from_rows(const SweepFolder& folder) {
  const SweptParameter* threshold = nullptr;
  for (const auto& s : folder.swept)
    if (s.param == kThresholdParam) threshold = &s;
  if (!threshold) return {};
  std::vector<std::string> labels;                           // first-seen order
  std::map<std::string, std::map<size_t, Sums>> sums;        // label -> threshold index -> sums
  for (const auto& row : folder.rows) {
    if (!row.contains(kThresholdParam)) continue;
    const auto at = std::find(threshold->values.begin(), threshold->values.end(), row[kThresholdParam]);
    if (at == threshold->values.end()) continue;
    const std::string label = other_values(row, folder.swept);
    if (!sums.count(label)) labels.push_back(label);
    Sums& s = sums[label][static_cast<size_t>(at - threshold->values.begin())];
    s.false_positives += number_or_zero(row, "E_FP");
    s.detected += number_or_zero(row, "truth_detected");
    s.truth += number_or_zero(row, "truth_count");
    s.datasets += 1;
  }
  std::vector<FrocCurve> curves;
  for (const auto& label : labels) {
    FrocCurve c{label.empty() ? "sweep" : label, {}};
    for (const auto& [index, s] : sums[label])
      if (s.truth > 0 && threshold->values[index].is_number())
        c.points.push_back({threshold->values[index].get<double>(), s.false_positives / s.datasets, s.detected / s.truth});
    curves.push_back(std::move(c));
  }
  return curves;
}

FrocCurve froc_curve_from_json(const nlohmann::json& froc, const std::string& path) {
  if (!froc.is_object() || !froc.contains("points") || !froc["points"].is_array())
    throw runtime_error(path, "expected an object with a list \"points\"");
  FrocCurve c{"froc.json", {}};
  for (size_t i = 0; i < froc["points"].size(); ++i) {
    const auto& p = froc["points"][i];
    if (!p.is_object() || !p.value("threshold", nlohmann::json()).is_number() ||
        !p.value("fp_per_dataset", nlohmann::json()).is_number())
      throw runtime_error(path, fmt::format("points[{}] needs numbers threshold and fp_per_dataset", i));
    if (!p.value("sensitivity", nlohmann::json()).is_number()) continue;  // no truth regions: undefined
    c.points.push_back({p["threshold"].get<double>(), p["fp_per_dataset"].get<double>(), p["sensitivity"].get<double>()});
  }
  return c;
}

}  // namespace stenomap
