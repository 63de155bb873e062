#include "reports/tables.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "framework/util/atomic_file.h"
#include "framework/util/results.h"

namespace stenomap {

namespace {

std::string cell(double v) { return fmt::format("{:.2f}", v); }

// The text of a swept value, as the table header shows it.
std::string value_text(const nlohmann::json& v) {
  if (v.is_number_float()) return fmt::format("{:g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

Table experiment_table(const std::string& title, const std::vector<nlohmann::json>& rows, const std::string& column,
                       const std::vector<std::string>& metrics) {
  Table t;
  t.title = title;
  if (column == "dataset" || column.empty()) {
    t.header = {"dataset"};
    for (const auto& m : metrics) t.header.push_back(m);
    std::vector<std::string> order;
    std::map<std::string, std::map<std::string, std::pair<double, int>>> acc;
    for (const auto& r : rows) {
      const std::string d = r["dataset"].get<std::string>();
      if (!acc.count(d)) order.push_back(d);
      for (const auto& m : metrics)
        if (r.contains(m) && r[m].is_number()) {
          acc[d][m].first += r[m].get<double>();
          acc[d][m].second += 1;
        }
    }
    for (const auto& d : order) {
      std::vector<std::string> line{d};
      for (const auto& m : metrics) {
        auto& [sum, n] = acc[d][m];
        line.push_back(n ? cell(sum / n) : "");
      }
      t.rows.push_back(line);
    }
    return t;
  }
  // Columns: the swept values in first-seen order; each cell the mean over datasets.
  std::vector<std::string> values;
  std::map<std::string, std::map<std::string, std::pair<double, int>>> acc;  // value -> metric -> (sum, n)
  for (const auto& r : rows) {
    if (!r.contains(column)) continue;
    const std::string v = value_text(r[column]);
    if (!acc.count(v)) values.push_back(v);
    for (const auto& m : metrics)
      if (r.contains(m) && r[m].is_number()) {
        acc[v][m].first += r[m].get<double>();
        acc[v][m].second += 1;
      }
  }
  t.header = {column};
  for (const auto& v : values) t.header.push_back(v);
  for (const auto& m : metrics) {
    std::vector<std::string> line{m};
    for (const auto& v : values) {
      auto& [sum, n] = acc[v][m];
      line.push_back(n ? cell(sum / n) : "");
    }
    t.rows.push_back(line);
  }
  return t;
}

std::string Table::to_markdown() const {
  std::string s = title.empty() ? "" : "**" + title + "**\n\n";
  s += "| " + fmt::format("{}", fmt::join(header, " | ")) + " |\n|";
  for (size_t i = 0; i < header.size(); ++i) s += i ? "---:|" : "---|";
  s += "\n";
  for (const auto& r : rows) s += "| " + fmt::format("{}", fmt::join(r, " | ")) + " |\n";
  return s;
}

std::string Table::to_csv() const {
  std::string s;
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + csv_cell(cells[i]);
    s += "\n";
  };
  line(header);
  for (const auto& r : rows) line(r);
  return s;
}

void write_table(const std::string& dir, const Table& t) {
  write_text_atomically((std::filesystem::path(dir) / "table.md").string(), t.to_markdown());
  write_text_atomically((std::filesystem::path(dir) / "table.csv").string(), t.to_csv());
}

}  // namespace stenomap
