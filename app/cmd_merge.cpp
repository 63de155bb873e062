// stenomap merge <dirs...> -o <dir>: combine sweep shards into the results one run gives.
#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "app/command.h"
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
  };
  auto o = std::make_shared<Opts>();
  app->add_option("shards", o->dirs, "Shard folders")->required();
  app->add_option("-o,--output", o->out, "Merged folder")->required();
  return {app, [o] {
            std::vector<nlohmann::json> rows;
            std::set<std::pair<size_t, size_t>> seen;
            nlohmann::json summary0;
            SweepSummary total;
            for (const auto& d : o->dirs) {
              const std::string jsonl = (fs::path(d) / "results.jsonl").string(), sj = (fs::path(d) / "summary.json").string();
              if (!fs::exists(jsonl)) throw runtime_error(jsonl, "no such file (is this a sweep folder?)");
              nlohmann::json s = read_json(sj);
              if (summary0.is_null()) summary0 = s;
              else if (s["provenance"]["config"] != summary0["provenance"]["config"])
                throw runtime_error(d, "was made by another experiment config than " + o->dirs.front());
              total.hessian_computations += s.value("hessian_computations", size_t(0));
              total.wall_s += s.value("wall_s", 0.0);
              for (auto& r : read_result_rows(jsonl))
                if (seen.insert({r["dataset_index"].get<size_t>(), r["point_index"].get<size_t>()}).second) rows.push_back(r);
            }
            total.points = summary0.value("points", size_t(0));
            total.datasets = summary0.value("datasets", size_t(0));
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
              fmt::print(stderr, "warning: {} of {} rows present (missing shards?)\n", rows.size(), total.points * total.datasets);
            fmt::print("merged {} rows from {} folders -> {}\n", rows.size(), o->dirs.size(), o->out);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(merge, 31, merge_command);

}  // namespace stenomap::cli
