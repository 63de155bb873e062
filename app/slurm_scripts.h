#pragma once
// Big sweeps go to a cluster through its scheduler (Slurm), never a home-made one:
// `stenomap sweep exp.yaml -o DIR --emit-slurm` writes
//   DIR/sweep.sbatch  a job array, task i runs `stenomap sweep --shard i/N -o DIR/shard_i`
//   DIR/merge.sbatch  `stenomap merge DIR/shard_* -o DIR`, then the report
//   DIR/submit.sh     submits the array and the merge with --dependency=afterok
#include <string>

namespace stenomap::cli {

// Returns the path of submit.sh. shards = 0: one per dataset of the experiment.
std::string emit_slurm_scripts(const std::string& experiment, const std::string& out_dir, size_t shards);

}  // namespace stenomap::cli
