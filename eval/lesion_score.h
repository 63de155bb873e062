#pragma once
// Lesion-level scoring: a detector's lesion list against the phantom's stenoses.
// Both sides are read from their JSON (the dataset's "stenoses", a lesions.json's
// "lesions"), so scoring knows nothing of the method that made the list.
//
// Matching: a lesion and a truth stenosis match when the lesion's centre lies within
// max(L_truth, L_lesion) / 2 + tolerance_mm of the stenosis centre; pairs are taken
// greedily by distance, each side at most once.
// At a threshold T (a lesion is positive when its degree >= T):
//   TP = significant stenoses matched by a positive lesion; FN = the other significant
//   ones; FP = positive lesions not matched to a significant stenosis;
//   sensitivity = TP / (TP + FN), PPV = TP / (TP + FP).
// Degree error: mean |estimated - true| in percentage points over the matched pairs.
// Grades 0-25, 25-50, 50-70, 70-100 %: every truth stenosis (unmatched: estimated 0)
// and every unmatched positive lesion (truth 0), with linearly weighted Cohen's kappa.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stenomap::eval {

struct TruthStenosis {
  std::array<double, 3> centre_mm{};
  double length_mm = 0, degree = 0;  // degree: fraction (obstruction)
  bool significant = false;
  std::string plaque, vessel;
};

struct DetectedLesion {
  std::array<double, 3> centre_mm{};
  double length_mm = 0, degree = 0;  // fraction
};

std::vector<TruthStenosis> truth_stenoses(const nlohmann::json& dataset_meta);   // its "stenoses"
std::vector<DetectedLesion> detected_lesions(const nlohmann::json& lesions_doc);  // its "lesions"

struct LesionMatch {
  int truth = -1, lesion = -1;  // indices; -1 when unmatched
  double distance_mm = 0;
};

struct LesionScore {
  int tp = 0, fn = 0, fp = 0;
  double sensitivity = 0, ppv = 0;
  double degree_error_points = 0;  // mean over matched pairs
  int matched = 0;
  std::array<std::array<int, 4>, 4> grades{};  // [truth grade][estimated grade]
  double kappa = 0;
  std::vector<LesionMatch> matches;
  nlohmann::json to_json() const;
};

int grade_of(double degree);  // 0: < 25 %, 1: < 50 %, 2: < 70 %, 3: >= 70 %

std::vector<LesionMatch> match_lesions(const std::vector<TruthStenosis>& truth,
                                       const std::vector<DetectedLesion>& lesions, double tolerance_mm);

LesionScore score_lesions(const std::vector<TruthStenosis>& truth, const std::vector<DetectedLesion>& lesions,
                          double threshold, double tolerance_mm);

// Linearly weighted Cohen's kappa of a square confusion table (1 when all agree).
double weighted_kappa(const std::array<std::array<int, 4>, 4>& table);

// Several datasets pooled: counts summed, ratios and kappa recomputed.
LesionScore pool(const std::vector<LesionScore>& scores);

}  // namespace stenomap::eval
