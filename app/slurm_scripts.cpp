#include "app/slurm_scripts.h"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

#include "framework/config/experiment.h"
#include "app/sweep_backend.h"
#include "framework/util/atomic_file.h"

namespace fs = std::filesystem;

namespace stenomap::cli {

namespace {

std::string self_path() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "stenomap" : p.string();
}

}  // namespace

std::string emit_slurm_scripts(const std::string& experiment, const std::string& out_dir, size_t shards) {
  const Experiment ex = load_experiment(experiment);  // validate before writing anything
  if (shards == 0) {
    size_t datasets = 0;
    const SweepBackend backend = plugin_sweep_backend();
    for (const auto& d : ex.datasets) datasets += backend.list(d, ex.seed).size();
    shards = std::max<size_t>(1, datasets);
  }
  ensure_directory(out_dir);
  const std::string bin = self_path(), exp = fs::weakly_canonical(fs::absolute(experiment)).string(),
                    dir = fs::weakly_canonical(fs::absolute(out_dir)).string();
  write_text_atomically((fs::path(dir) / "sweep.sbatch").string(),
                        fmt::format("#!/bin/bash\n"
                                    "# stenomap sweep of {exp}: task i of {n} runs the i-th shard.\n"
                                    "#SBATCH --job-name={name}\n"
                                    "#SBATCH --array=1-{n}\n"
                                    "#SBATCH --output={dir}/shard_%a.log\n"
                                    "set -euo pipefail\n"
                                    "i=${{SLURM_ARRAY_TASK_ID}}\n"
                                    "{bin} --quiet --threads ${{SLURM_CPUS_PER_TASK:-0}} sweep {exp} -o {dir}/shard_$i --shard $i/{n} "
                                    "$([ -f {dir}/shard_$i/results.jsonl ] && echo --resume)\n",
                                    fmt::arg("exp", exp), fmt::arg("n", shards), fmt::arg("name", ex.name), fmt::arg("dir", dir),
                                    fmt::arg("bin", bin)));
  write_text_atomically((fs::path(dir) / "merge.sbatch").string(),
                        fmt::format("#!/bin/bash\n"
                                    "# Merges the {n} shards of {exp} and writes the report.\n"
                                    "#SBATCH --job-name={name}-merge\n"
                                    "#SBATCH --output={dir}/merge.log\n"
                                    "set -euo pipefail\n"
                                    "{bin} merge $(for i in $(seq 1 {n}); do echo {dir}/shard_$i; done) -o {dir}\n"
                                    "{bin} report {dir}\n",
                                    fmt::arg("exp", exp), fmt::arg("n", shards), fmt::arg("name", ex.name), fmt::arg("dir", dir),
                                    fmt::arg("bin", bin)));
  const std::string submit = (fs::path(dir) / "submit.sh").string();
  write_text_atomically(submit, fmt::format("#!/bin/bash\n"
                                            "# Submits the shard array, then the merge once every shard succeeded.\n"
                                            "set -euo pipefail\n"
                                            "array=$(sbatch --parsable {dir}/sweep.sbatch)\n"
                                            "merge=$(sbatch --parsable --dependency=afterok:${{array%%;*}} {dir}/merge.sbatch)\n"
                                            "echo \"$array $merge\"\n",
                                            fmt::arg("dir", dir)));
  fs::permissions(submit, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
  return submit;
}

}  // namespace stenomap::cli
