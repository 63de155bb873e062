#pragma once
// The points of a sweep: the experiment's axes expanded as a grid (every combination,
// the last axis fastest) or zipped (element-wise), each point the pipeline and scoring
// parameters it sets. Point ids are stable: the same config gives the same ids.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/config/experiment.h"

namespace stenomap {

struct SweepPoint {
  size_t index = 0;
  std::string id;            // "p0003"
  ParamSet pipeline;         // resolved pipeline parameters at this point
  ParamSet scoring;          // resolved scoring parameters (empty schema without scoring)
  nlohmann::json values;     // the swept values only, {"T_noise": 0.0025, "scoring.threshold": 0.3}
};

std::vector<SweepPoint> expand_points(const Experiment& ex);

// The pipeline parameters as canonical text: equal text, equal map (used to reuse maps
// across points that differ only in scoring).
std::string pipeline_key(const SweepPoint& p);

// Shards: "i/N" (1-based) selects a contiguous, deterministic block of the
// (dataset, point) pairs; `all` when empty.
struct Shard {
  size_t index = 1, count = 1;
  static Shard parse(const std::string& text);  // usage error on bad text
  bool contains(size_t pair, size_t pairs) const;
};

}  // namespace stenomap
