#pragma once
// Hand-built sweep folders for the report tests: rows for datasets "a" and "b" over a
// T_noise axis (optionally crossed with a scoring.threshold axis), a summary.json with
// provenance, and a tiny PNG in figures/.
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support.h"

namespace stenomap::test {

inline const std::vector<double> kNoise{0.0025, 0.0035, 0.008};
inline const std::vector<double> kThresholds{0.3, 0.5};

// E_FP and E_FN per dataset (a, b) and T_noise index: the means over datasets are
// E_FP 3, 1.5, 0.5 and E_FN 0.5, 1, 2.5.
inline const double kFP[2][3] = {{4, 2, 1}, {2, 1, 0}};
inline const double kFN[2][3] = {{0, 1, 2}, {1, 1, 3}};

// With a threshold axis, the higher threshold adds `t` to E_FN and removes it from E_FP.
inline nlohmann::json sweep_row(size_t d, size_t n, size_t t, bool with_threshold) {
  const size_t points_per_noise = with_threshold ? kThresholds.size() : 1;
  const size_t p = n * points_per_noise + t;
  nlohmann::json r{{"dataset", d ? "b" : "a"}, {"dataset_index", d},     {"point", "p000" + std::to_string(p)},
                   {"point_index", p},         {"T_noise", kNoise[n]},   {"E_FP", kFP[d][n] - double(t)},
                   {"E_FN", kFN[d][n] + double(t)}, {"truth_count", 4},  {"truth_detected", 4 - kFN[d][n] - double(t)},
                   {"threshold", with_threshold ? kThresholds[t] : 0.5}, {"ppv", nullptr}};
  if (with_threshold) r["scoring.threshold"] = kThresholds[t];
  return r;
}

inline void write_sweep_folder(const std::string& dir, bool with_threshold = false) {
  std::string jsonl;
  for (size_t d = 0; d < 2; ++d)
    for (size_t n = 0; n < kNoise.size(); ++n)
      for (size_t t = 0; t < (with_threshold ? kThresholds.size() : 1); ++t) jsonl += sweep_row(d, n, t, with_threshold).dump() + "\n";
  write_file(dir + "/results.jsonl", jsonl);
  nlohmann::json axes = nlohmann::json::array({{{"param", "T_noise"}, {"values", kNoise}}});
  if (with_threshold) axes.push_back({{"param", "scoring.threshold"}, {"values", kThresholds}});
  nlohmann::json config{{"name", "table_test"},
                        {"description", "Test table: E_FP / E_FN against T_noise"},
                        {"datasets", {{{"suite", "test2"}}}},
                        {"pipeline", {{"measure", "stenosis_map"}, {"params", nlohmann::json::object()}}},
                        {"sweep", {{"mode", "grid"}, {"axes", axes}}},
                        {"scoring", {{"scorer", "regions"}, {"params", {{"threshold", 0.5}}}}},
                        {"outputs", {{"table", {{"column", "T_noise"}, {"rows", {"E_FP", "E_FN"}}}}}}};
  nlohmann::json summary{{"points", kNoise.size()}, {"datasets", 2}, {"rows", 6}, {"rows_run", 6},
                         {"hessian_computations", 6}, {"wall_s", 12.5}};
  summary["provenance"] = {{"config", config},          {"code_version", "v0.1-test"},
                           {"libraries", {{"itk", "5.2.1"}, {"eigen", "3.4.0"}}},
                           {"host", "testhost"},        {"date", "2026-01-02T03:04:05Z"},
                           {"command", "stenomap sweep exp.yaml -o out"}};
  write_file(dir + "/summary.json", summary.dump(2));
  std::filesystem::create_directories(dir + "/figures");
  cv::Mat png(3, 4, CV_8UC3, cv::Scalar(10, 200, 30));
  png.at<cv::Vec3b>(1, 2) = {255, 0, 128};
  cv::imwrite(dir + "/figures/tiny.png", png);
}

}  // namespace stenomap::test
