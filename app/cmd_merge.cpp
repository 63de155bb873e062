// stenomap merge <dirs...> -o <dir>: combine sweep shards into the results one run gives.
#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "app/command.h"
#include "framework/sweep/sweep_plan.h"
#include "framework/sweep/sweep_runner.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/results.h"
#include "reports/tables.h"

namespace fs = std::filesystem;

namespace stenomap::cli {

Command merge_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("merge", "Merge the folders of sweep shards (--shard i/N) into one result folder");
  set_example(app, "stenomap merge out/t38/shard_1 out/t38/shard_2 -o out/t38");
  struct Opts {
    std::vector<std::string> dirs;
    std::string out;
    bool allow_incomplete = false;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("shards", o->dirs, "Shard folders")->required();
  app->add_option("-o,--output", o->out, "Merged folder")->required();
  app->add_flag("--allow-incomplete", o->allow_incomplete,
                "Merge even when (dataset, point) pairs are missing (a shard failed); the table then lacks them");
  return {app, [o] {
            std::vector<nlohmann::json> rows;
            std::map<std::pair<size_t, size_t>, size_t> seen;  // pair -> its row
            std::vector<std::string> where;                      // the folder of each row
            nlohmann::json summary0;
            SweepSummary total;
            for (const auto& d : o->dirs) {
              const std::string jsonl = (fs::path(d) / "results.jsonl").string(), sj = (fs::path(d) / "summary.json").string();
              if (!fs::exists(jsonl)) throw runtime_error(jsonl, "no such file (is this a sweep folder?)");
              if (!fs::exists(sj))
                throw runtime_error(d, "holds no summary.json: its sweep did not finish; rerun it with the same --shard and "
                                       "--resume, then merge");
              nlohmann::json s = read_json(sj);
              if (summary0.is_null()) summary0 = s;
              else if (s["provenance"]["config"] != summary0["provenance"]["config"])
                throw runtime_error(d, "was made by another experiment config than " + o->dirs.front());
              total.hessian_computations += s.value("hessian_computations", size_t(0));
              total.wall_s += s.value("wall_s", 0.0);
              for (auto& r : read_result_rows(jsonl)) {
                const std::pair<size_t, size_t> key{r["dataset_index"].get<size_t>(), r["point_index"].get<size_t>()};
                const auto [at, fresh] = seen.emplace(key, rows.size());
                if (fresh) {
                  rows.push_back(r);
                  where.push_back(d);
                } else if (rows[at->second] != r) {
                  // The same pair twice (overlapping shards, a shard run twice) must agree.
                  throw runtime_error(d, fmt::format("its row for dataset {} point {} differs from the one in {}; the "
                                                     "shards were not made by one run of one config",
                                                     r.value("dataset", std::string()), r.value("point", std::string()),
                                                     where[at->second]));
                }
              }
            }
            total.points = summary0.value("points", size_t(0));
            total.datasets = summary0.value("datasets", size_t(0));
            if (rows.size() != total.points * total.datasets && !o->allow_incomplete) {
              // Name the first missing pair and the shard it belongs to.
              const size_t pairs = total.points * total.datasets;
              std::string first;
              for (size_t d = 0; d < total.datasets && first.empty(); ++d)
                for (size_t p = 0; p < total.points && first.empty(); ++p)
                  if (!seen.count({d, p})) {
                    const size_t pair = d * total.points + p;
                    const size_t count = Shard::parse(summary0.value("shard", std::string("1/1"))).count;
                    size_t shard = 1;
                    for (size_t i = 1; i <= count; ++i)
                      if (Shard{i, count}.contains(pair, pairs)) shard = i;
                    first = fmt::format("dataset index {} point index {} (shard {}/{})", d, p, shard, count);
                  }
              throw runtime_error(o->dirs.front(), fmt::format("the shards hold {} of the {} (dataset, point) pairs; first "
                                                               "missing: {}; run that shard (--resume continues a failed one), "
                                                               "or merge with --allow-incomplete",
                                                               rows.size(), pairs, first));
            }
            total.rows = total.rows_run = rows.size();
            const nlohmann::json config = summary0["provenance"]["config"];
            ensure_directory(o->out);
            write_sweep_outputs(o->out, rows, total, config);
            const auto& table = config["outputs"]["table"];
            std::string column = table.value("column", std::string("dataset"));
            if (column.empty()) column = "dataset";
            write_table(o->out, experiment_table(config.value("description", config.value("name", std::string())), rows, column,
                                                 table["rows"].get<std::vector<std::string>>()));
            if (rows.size() != total.points * total.datasets)
              fmt::print(stderr, "stenomap: warning: {} of {} rows present (--allow-incomplete)\n", rows.size(),
                         total.points * total.datasets);
            fmt::print("merged {} rows from {} folders -> {}\n", rows.size(), o->dirs.size(), o->out);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(merge, 31, merge_command);

}  // namespace stenomap::cli
