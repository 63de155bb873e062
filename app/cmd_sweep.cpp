// stenomap sweep <exp.yaml> -o <dir> [--dry-run] [--resume] [--shard i/N]
#include <fmt/format.h>

#include "app/backend_option.h"
#include "app/command.h"
#include "app/slurm_scripts.h"
#include "app/sweep_backend.h"
#include "framework/config/experiment.h"
#include "framework/util/error.h"

namespace stenomap::cli {

Command sweep_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("sweep", "Run an experiment's parameter sweep over its datasets and score every point");
  set_example(app, "stenomap sweep experiments/table3_8.yaml -o out/table3_8");
  struct Opts {
    std::string config, out, shard, cache_dir, backend = "auto";
    bool dry_run = false, resume = false, emit_slurm = false;
    size_t shards = 0, jobs = 1;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("experiment", o->config, "Experiment YAML")->required();
  app->add_option("-o,--output", o->out, "Output folder (results.jsonl, results.csv, summary.json, table.md)");
  app->add_flag("--dry-run", o->dry_run, "Validate and print the plan (datasets x points); run nothing");
  app->add_flag("--resume", o->resume, "Continue an interrupted sweep in the same folder");
  app->add_option("--shard", o->shard, "Run the i-th of N deterministic blocks of the (dataset, point) pairs, i/N");
  app->add_option("--jobs", o->jobs, "Datasets to run at once (memory holds as many); the outputs are the same for any value")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  app->add_option("--cache-dir", o->cache_dir,
                  "Keep eigen fields on disk here, keyed by input hash, sigma, window and normalisation, so later runs reuse them");
  app->add_flag("--emit-slurm", o->emit_slurm,
                "Write <dir>/sweep.sbatch (a Slurm job array over the shards), merge.sbatch and submit.sh; run nothing");
  app->add_option("--shards", o->shards, "Shards of the Slurm job array (default: one per dataset)");
  add_backend_option(app, o->backend);
  return {app, [o] {
            Experiment ex = load_experiment(o->config);
            if (o->out.empty() && !o->dry_run) throw usage_error("-o", "an output folder is required (or use --dry-run)");
            if (o->emit_slurm) {
              if (o->out.empty()) throw usage_error("-o", "--emit-slurm needs the output folder");
              const std::string submit = emit_slurm_scripts(o->config, o->out, o->shards);
              fmt::print("wrote {} (run it on the cluster's login node: bash {})\n", submit, submit);
              return 0;
            }
            SweepOptions opt{o->out, o->resume, Shard::parse(o->shard), o->dry_run, o->jobs};
            SweepSummary s = run_experiment(ex, opt, o->cache_dir, resolve_backend(o->backend));
            if (!o->dry_run)
              fmt::print("{}: {} rows ({} run now) over {} datasets x {} points, {} Hessian computations, {:.1f} s -> {}\n",
                         ex.name, s.rows, s.rows_run, s.datasets, s.points, s.hessian_computations, s.wall_s, o->out);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(sweep, 30, sweep_command);

}  // namespace stenomap::cli
