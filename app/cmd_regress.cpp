// stenomap regress [--update]: the default pipeline's scores on the regression phantoms
// against tests/regression/phantom_scores.json; differences beyond the stated
// tolerances are printed and fail (exit 1).
#include <fmt/format.h>

#include <cmath>
#include <unistd.h>

#include <filesystem>

#include "app/command.h"
#include "app/sweep_backend.h"
#include "framework/config/experiment.h"
#include "framework/util/error.h"
#include "framework/util/results.h"

namespace fs = std::filesystem;

namespace stenomap::cli {

namespace {

// Per-dataset metrics of the first point: {"dataset": {"E_FP": 3, ...}}.
nlohmann::json scores_of(const std::vector<nlohmann::json>& rows, const std::vector<std::string>& metrics) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& r : rows)
    if (r["point_index"] == 0)
      for (const auto& m : metrics) out[r["dataset"].get<std::string>()][m] = r.value(m, nlohmann::json());
  return out;
}

}  // namespace

Command regress_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("regress", "Check (or --update) the regression scores of the default pipeline on phantoms");
  set_example(app, "stenomap regress --update");
  struct Opts {
    std::string experiment = "experiments/regression.yaml", golden = "tests/regression/phantom_scores.json", work;
    bool update = false;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("--experiment", o->experiment, "Regression experiment")->capture_default_str();
  app->add_option("--golden", o->golden, "Golden scores JSON")->capture_default_str();
  app->add_option("--work", o->work, "Folder for the sweep (default: a temporary one)");
  app->add_flag("--update", o->update, "Rewrite the golden file with the current scores (on purpose only)");
  return {app, [o] {
            Experiment ex = load_experiment(o->experiment);
            const std::string work = o->work.empty() ? (fs::temp_directory_path() / fmt::format("stenomap-regress-{}", ::getpid())).string() : o->work;
            fs::remove_all(work);
            run_experiment(ex, SweepOptions{work, false, {}, false});
            const auto rows = read_result_rows((fs::path(work) / "results.jsonl").string());
            if (o->work.empty()) fs::remove_all(work);

            const bool have_golden = fs::exists(o->golden);
            const nlohmann::json golden = have_golden ? read_json(o->golden) : nlohmann::json::object();
            const nlohmann::json tolerance = golden.value("tolerance", nlohmann::json{{"E_FP", 2}, {"E_FN", 0}});
            std::vector<std::string> metrics;
            for (const auto& [k, _] : tolerance.items()) metrics.push_back(k);
            const nlohmann::json now = scores_of(rows, metrics);
            if (o->update) {
              nlohmann::json doc{{"experiment", o->experiment},
                                 {"note", "absolute tolerance per metric; rewrite with `stenomap regress --update` on purpose"},
                                 {"tolerance", tolerance},
                                 {"scores", now}};
              write_json(o->golden, doc);
              fmt::print("wrote {} ({} datasets)\n", o->golden, now.size());
              return 0;
            }
            if (!have_golden) throw runtime_error(o->golden, "no such file; create it with `stenomap regress --update`");
            int failures = 0;
            for (const auto& [dataset, want] : golden["scores"].items()) {
              if (!now.contains(dataset)) {
                fmt::print("{}: missing from the current run\n", dataset), ++failures;
                continue;
              }
              for (const auto& m : metrics) {
                const auto &w = want[m], &g = now[dataset][m];
                const bool both_numbers = w.is_number() && g.is_number();
                const double diff = both_numbers ? std::abs(g.get<double>() - w.get<double>()) : 0.0;
                if ((both_numbers && diff > tolerance[m].get<double>()) || (!both_numbers && w != g)) {
                  fmt::print("{} {}: golden {} now {} (tolerance {})\n", dataset, m, w.dump(), g.dump(), tolerance[m].dump());
                  ++failures;
                }
              }
            }
            for (const auto& [dataset, _] : now.items())
              if (!golden["scores"].contains(dataset)) fmt::print("{}: new dataset, not in the golden file\n", dataset), ++failures;
            fmt::print("regression: {} datasets, {} differences beyond tolerance\n", now.size(), failures);
            return failures ? 1 : 0;
          }};
}

STENOMAP_REGISTER_COMMAND(regress, 32, regress_command);

}  // namespace stenomap::cli
