#include "eval/lesion_score.h"

#include <algorithm>
#include <cmath>

#include "framework/util/error.h"

namespace stenomap::eval {
namespace {

std::array<double, 3> point(const nlohmann::json& j, const char* key, const char* where) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3)
    throw runtime_error(where, std::string("expected '") + key + "' as [x, y, z] in mm");
  return {j[key][0].get<double>(), j[key][1].get<double>(), j[key][2].get<double>()};
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

void finish(LesionScore& s) {
  s.sensitivity = s.tp + s.fn ? double(s.tp) / (s.tp + s.fn) : 1.0;
  s.ppv = s.tp + s.fp ? double(s.tp) / (s.tp + s.fp) : 1.0;
  s.kappa = weighted_kappa(s.grades);
}

}  // namespace

std::vector<TruthStenosis> truth_stenoses(const nlohmann::json& meta) {
  std::vector<TruthStenosis> out;
  if (!meta.contains("stenoses")) return out;
  for (const auto& s : meta["stenoses"]) {
    TruthStenosis t;
    t.centre_mm = point(s, "centre_mm", "dataset stenoses");
    t.length_mm = s.value("length_mm", 0.0);
    t.degree = s.value("obstruction_percent", 0.0) / 100.0;
    t.significant = s.value("significant", false);
    t.plaque = s.value("plaque", "");
    t.vessel = s.value("vessel", "");
    out.push_back(t);
  }
  return out;
}

std::vector<DetectedLesion> detected_lesions(const nlohmann::json& doc) {
  std::vector<DetectedLesion> out;
  if (!doc.contains("lesions") || !doc["lesions"].is_array())
    throw runtime_error("lesions", "expected a 'lesions' array (stenomap lesions -o lesions.json)");
  for (const auto& l : doc["lesions"]) {
    DetectedLesion d;
    d.centre_mm = point(l, "centre_mm", "lesions");
    d.length_mm = l.value("length_mm", 0.0);
    d.degree = l.value("degree_percent", 0.0) / 100.0;
    out.push_back(d);
  }
  return out;
}

int grade_of(double degree) { return degree < 0.25 ? 0 : degree < 0.5 ? 1 : degree < 0.7 ? 2 : 3; }

std::vector<LesionMatch> match_lesions(const std::vector<TruthStenosis>& truth,
                                       const std::vector<DetectedLesion>& lesions, double tolerance_mm) {
  std::vector<LesionMatch> pairs;
  for (size_t t = 0; t < truth.size(); ++t)
    for (size_t l = 0; l < lesions.size(); ++l) {
      const double d = distance(truth[t].centre_mm, lesions[l].centre_mm);
      if (d <= 0.5 * std::max(truth[t].length_mm, lesions[l].length_mm) + tolerance_mm)
        pairs.push_back({static_cast<int>(t), static_cast<int>(l), d});
    }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.distance_mm < b.distance_mm; });
  std::vector<uint8_t> t_used(truth.size(), 0), l_used(lesions.size(), 0);
  std::vector<LesionMatch> out;
  for (const auto& p : pairs) {
    if (t_used[p.truth] || l_used[p.lesion]) continue;
    t_used[p.truth] = l_used[p.lesion] = 1;
    out.push_back(p);
  }
  return out;
}

LesionScore score_lesions(const std::vector<TruthStenosis>& truth, const std::vector<DetectedLesion>& lesions,
                          double threshold, double tolerance_mm) {
  LesionScore s;
  s.matches = match_lesions(truth, lesions, tolerance_mm);
  std::vector<int> lesion_of(truth.size(), -1), truth_of(lesions.size(), -1);
  for (const auto& m : s.matches) lesion_of[m.truth] = m.lesion, truth_of[m.lesion] = m.truth;
  double err = 0;
  for (size_t t = 0; t < truth.size(); ++t) {
    const int l = lesion_of[t];
    const bool positive = l >= 0 && lesions[l].degree >= threshold;
    if (truth[t].significant) (positive ? s.tp : s.fn) += 1;
    const double est = l >= 0 ? lesions[l].degree : 0.0;
    if (l >= 0) {
      err += 100.0 * std::abs(est - truth[t].degree);
      ++s.matched;
    }
    s.grades[grade_of(truth[t].degree)][grade_of(est)] += 1;
  }
  for (size_t l = 0; l < lesions.size(); ++l) {
    if (lesions[l].degree < threshold) continue;
    const int t = truth_of[l];
    if (t < 0 || !truth[t].significant) ++s.fp;
    if (t < 0) s.grades[0][grade_of(lesions[l].degree)] += 1;
  }
  s.degree_error_points = s.matched ? err / s.matched : 0.0;
  finish(s);
  return s;
}

double weighted_kappa(const std::array<std::array<int, 4>, 4>& table) {
  double n = 0, row[4] = {0, 0, 0, 0}, col[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) n += table[i][j], row[i] += table[i][j], col[j] += table[i][j];
  if (n == 0) return 1.0;
  double observed = 0, expected = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double w = std::abs(i - j) / 3.0;  // linear disagreement weight
      observed += w * table[i][j] / n;
      expected += w * row[i] * col[j] / (n * n);
    }
  return expected > 0 ? 1.0 - observed / expected : 1.0;
}

LesionScore pool(const std::vector<LesionScore>& scores) {
  LesionScore p;
  double err = 0;
  for (const auto& s : scores) {
    p.tp += s.tp, p.fn += s.fn, p.fp += s.fp, p.matched += s.matched;
    err += s.degree_error_points * s.matched;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) p.grades[i][j] += s.grades[i][j];
  }
  p.degree_error_points = p.matched ? err / p.matched : 0.0;
  finish(p);
  return p;
}

nlohmann::json LesionScore::to_json() const {
  return {{"tp", tp}, {"fn", fn}, {"fp", fp}, {"sensitivity", sensitivity}, {"ppv", ppv},
          {"degree_error_points", degree_error_points}, {"matched", matched}, {"grades", grades},
          {"weighted_kappa", kappa}};
}

}  // namespace stenomap::eval
