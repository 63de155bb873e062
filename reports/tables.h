#pragma once
// Experiment tables in the dissertation's layout, from a sweep's rows.
//   column = a swept parameter: rows E_FP and E_FN (or the configured metrics) averaged
//            over datasets, one column per value (Tables 3.5-3.9);
//   column = "dataset": one row per dataset, one column per metric (Table 3.3).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stenomap {

struct Table {
  std::string title;
  std::vector<std::string> header;              // first cell is the row label header
  std::vector<std::vector<std::string>> rows;   // first cell is the row label
  std::string to_markdown() const;
  std::string to_csv() const;
};

// `column` and `metrics` as in the experiment's outputs.table.
Table experiment_table(const std::string& title, const std::vector<nlohmann::json>& rows, const std::string& column,
                       const std::vector<std::string>& metrics);

// Writes table.md and table.csv into `dir`.
void write_table(const std::string& dir, const Table& t);

}  // namespace stenomap
