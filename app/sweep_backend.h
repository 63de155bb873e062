#pragma once
// The CLI's wiring of the sweep runner to the registry's plugins: phantoms (or image
// files) as datasets, measures with a per-dataset eigen-field cache, scorers.
#include "framework/sweep/sweep_runner.h"
#include "methods/hessian/hessian_eigen.h"

namespace stenomap::cli {

// cache_dir: where eigen fields are kept on disk between runs ("": memory only).
SweepBackend plugin_sweep_backend(const std::string& cache_dir = "", ComputeBackend hessian = ComputeBackend::Cpu);

// Runs an experiment into `opt.out_dir` and writes its table (table.md, table.csv).
SweepSummary run_experiment(const Experiment& ex, const SweepOptions& opt, const std::string& cache_dir = "",
                            ComputeBackend hessian = ComputeBackend::Cpu);

}  // namespace stenomap::cli
