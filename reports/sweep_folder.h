#pragma once
// A finished sweep folder as the report reads it (see framework/sweep/sweep_runner.h):
// results.jsonl, summary.json (its provenance.config is the resolved experiment), and
// optionally figures/*.png and froc.json.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stenomap {

struct SweptParameter {
  std::string param;                  // a pipeline parameter or "scoring.<name>", the row key
  std::vector<nlohmann::json> values; // in the config's order
};

struct SweepFolder {
  std::string dir;
  std::vector<nlohmann::json> rows;      // one per (dataset, point)
  nlohmann::json summary;                // summary.json as written
  nlohmann::json config;                 // summary.provenance.config
  std::vector<SweptParameter> swept;     // config.sweep.axes
  std::vector<std::string> figures;      // figures/*.png, relative to dir, sorted by name
  nlohmann::json froc;                   // froc.json, null when absent
  std::vector<SweepFolder> compared;     // other sweeps whose FROC curves join this one's
};

// Runtime errors name the missing folder or file, or the file and key that is malformed.
SweepFolder read_sweep_folder(const std::string& dir);

}  // namespace stenomap
