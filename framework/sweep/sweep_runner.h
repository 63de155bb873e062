#pragma once
// The sweep runner: every (dataset, point) pair of an experiment, in dataset-major
// order so that each dataset is loaded once and its eigen fields are computed once per
// (sigma, window) and reused for every threshold (the backend's per-dataset cache);
// points that differ only in scoring reuse the map. Datasets run one after another,
// each read when the sweep reaches it and freed after its points, so memory holds one
// dataset at a time (or `jobs` at a time, see SweepOptions); a dataset none of whose
// pairs this run does (another shard's, or finished before a resume) is not read at all.
// Each measure is multi-threaded inside.
//
// Output folder:
//   results.jsonl  one JSON row per (dataset, point), appended and flushed as it is done
//   results.csv    the same rows as CSV (written at the end)
//   summary.json   points, datasets, rows, hessian_computations, wall_s, provenance
// An interrupted sweep continues with resume = true: finished rows are kept, a torn
// last line is dropped, and only missing pairs run.
//
// The runner knows no method, phantom or scorer: the CLI wires a SweepBackend to the
// registry's plugins.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/config/experiment.h"
#include "framework/sweep/dataset_cache.h"
#include "framework/sweep/sweep_plan.h"
#include "framework/volume/volume.h"

namespace stenomap {

struct SweepDataset {
  std::string name;
  Volume<float> image;
  Volume<uint8_t> truth;      // may be empty
  Volume<uint16_t> segments;  // may be empty
  nlohmann::json grades;      // may be null
};

// One dataset of an experiment: its name, known before any voxel is read, and how to
// read it.
struct DatasetSource {
  std::string name;
  std::function<SweepDataset()> load;
};

struct SweepBackend {
  // The datasets one entry of `datasets:` stands for, not yet read.
  std::function<std::vector<DatasetSource>(const DatasetSpec&, int64_t seed)> list;
  // A per-dataset cache, handed back to `measure` for every point of that dataset.
  std::function<std::unique_ptr<DatasetCache>()> make_cache;
  std::function<Volume<float>(const SweepDataset&, const std::string& measure, const ParamSet&, DatasetCache&)> measure;
  // Flat metrics of one map (E_FP, E_FN, sensitivity, ...).
  std::function<nlohmann::json(const Volume<float>& map, const SweepDataset&, const std::string& scorer, const ParamSet&)>
      score;
};

struct SweepOptions {
  std::string out_dir;
  bool resume = false;
  Shard shard;
  bool dry_run = false;
  // Datasets run at once (each with its own thread; the measures share the TBB pool).
  // Memory holds this many datasets; the outputs are the same for any value.
  size_t jobs = 1;
};

struct SweepSummary {
  size_t points = 0, datasets = 0, rows = 0, rows_run = 0, hessian_computations = 0;
  double wall_s = 0;
  std::string shard = "1/1";  // the block of (dataset, point) pairs this folder holds
  nlohmann::json to_json() const;
};

// The plan as text (datasets x points), for --dry-run.
std::string describe_plan(const Experiment& ex, const std::vector<std::string>& dataset_names,
                          const std::vector<SweepPoint>& points);

SweepSummary run_sweep(const Experiment& ex, const SweepBackend& backend, const SweepOptions& opt);

// Reads results.jsonl (dropping a torn last line).
std::vector<nlohmann::json> read_result_rows(const std::string& jsonl_path);

// Rows sorted by (dataset_index, point_index) -> results.csv and summary.json in `dir`.
void write_sweep_outputs(const std::string& dir, std::vector<nlohmann::json> rows, const SweepSummary& summary,
                         const nlohmann::json& config);

}  // namespace stenomap
