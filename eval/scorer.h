#pragma once
// The scorer plugin interface (PluginKind::Scorer). A scorer judges one dataset's map
// against that dataset's reference; it never knows which method made the map.
//
//   const auto& make = Registry::instance().factory<eval::ScorerFactory>(PluginKind::Scorer, "regions");
//   std::unique_ptr<eval::Scorer> scorer = make(params);          // params: the declared ParamSet
//   eval::Score s = scorer->score({.map = &map, .truth = &truth});
//
// Registered: `regions` (eq. 3.15, needs truth) and `segments` (eq. 3.16-3.17, needs
// segments and grades); see eval/scorer_plugins.cpp and docs/scoring.md.
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "eval/region_score.h"
#include "eval/segment_grades.h"
#include "eval/segment_score.h"
#include "framework/registry/parameter.h"
#include "framework/volume/volume.h"

namespace stenomap::eval {

struct ScoreInput {
  const Volume<float>* map = nullptr;         // values in [0, 1]
  const Volume<uint8_t>* truth = nullptr;     // regions: 0 = background, 1..n
  const Volume<uint16_t>* segments = nullptr; // segment ids, 0 = none
  const SegmentGrades* grades = nullptr;
  // Names used in error messages (file paths when known).
  std::string map_name = "the map", truth_name = "the truth", segments_name = "the segments";
};

struct Score {
  nlohmann::json metrics;  // flat numbers (or null) for one results row, e.g. {threshold, E_FP, E_FN, ...}
  nlohmann::json detail;   // the full result: per-region or per-segment entries
};

class Scorer {
 public:
  virtual ~Scorer() = default;
  // Thread-safe (no state). Throws a usage error when a required input is missing, a
  // runtime error naming the inputs when their grids differ.
  virtual Score score(const ScoreInput& input) const = 0;
};

using ScorerFactory = std::function<std::unique_ptr<Scorer>(const ParamSet& params)>;

// The options a `regions` / `segments` parameter set stands for (a usage error for a
// connectivity other than 6, 18 or 26).
RegionScoreOptions region_score_options(const ParamSet& regions_params);
SegmentScoreOptions segment_score_options(const ParamSet& segments_params);

}  // namespace stenomap::eval
