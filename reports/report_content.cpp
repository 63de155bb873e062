#include "reports/report_content.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>

#include "framework/util/error.h"
#include "reports/sweep_plots.h"

namespace stenomap {

namespace {

std::string text_of(const nlohmann::json& v) {
  if (v.is_null()) return "n/a";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return fmt::format("{:.4g}", v.get<double>());
  return v.dump();
}

// The config's string at `pointer`, or `fallback` when it is absent or not a string.
std::string config_string(const SweepFolder& f, const char* pointer, const std::string& fallback) {
  const nlohmann::json::json_pointer at(pointer);
  return f.config.contains(at) && f.config[at].is_string() ? f.config[at].get<std::string>() : fallback;
}

// outputs.table.rows: the metrics of the tables and plots (E_FP and E_FN by default).
std::vector<std::string> table_metrics(const SweepFolder& f) {
  const nlohmann::json::json_pointer at("/outputs/table/rows");
  std::vector<std::string> metrics;
  if (f.config.contains(at) && f.config[at].is_array())
    for (const auto& m : f.config[at])
      if (m.is_string()) metrics.push_back(m.get<std::string>());
  return metrics.empty() ? std::vector<std::string>{"E_FP", "E_FN"} : metrics;
}

// The configured table column first, then every other swept parameter; "dataset"
// when nothing is swept.
std::vector<Table> experiment_tables(const SweepFolder& f, const std::string& title) {
  const std::vector<std::string> metrics = table_metrics(f);
  std::vector<std::string> columns;
  const std::string configured = config_string(f, "/outputs/table/column", "");
  if (!configured.empty()) columns.push_back(configured);
  for (const auto& s : f.swept)
    if (std::find(columns.begin(), columns.end(), s.param) == columns.end()) columns.push_back(s.param);
  if (columns.empty()) columns.push_back("dataset");
  std::vector<Table> tables;
  for (size_t i = 0; i < columns.size(); ++i)
    tables.push_back(experiment_table(i ? fmt::format("{} by {}", fmt::join(metrics, ", "), columns[i]) : title, f.rows,
                                      columns[i], metrics));
  return tables;
}

std::string file_stem(const std::string& param) {
  std::string s = param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  return s;
}

std::vector<ReportPlot> plots(const SweepFolder& f) {
  std::vector<ReportPlot> out;
  const std::vector<std::string> metrics = table_metrics(f);
  for (const auto& p : f.swept) {
    const std::string caption = fmt::format("{} against {}: thick, the mean over datasets; thin, each dataset",
                                            fmt::join(metrics, " and "), p.param);
    out.push_back({file_stem(p.param), caption, render_svg(parameter_plot(f, p, metrics))});
  }
  if (auto froc = froc_plot(f))
    out.push_back({"froc", "FROC: false positives per dataset against sensitivity (truth regions pooled over datasets)",
                   render_svg(*froc)});
  return out;
}

std::vector<ReportFigure> figures(const SweepFolder& f) {
  std::vector<ReportFigure> out;
  for (const auto& rel : f.figures) {
    const std::string path = (std::filesystem::path(f.dir) / rel).string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw runtime_error(path, "cannot read");
    out.push_back({rel, std::string(std::istreambuf_iterator<char>(in), {})});
  }
  return out;
}

// "Per dataset at the first point (p0000, T_noise = 0.0025)".
std::string first_point_title(const SweepFolder& f, const nlohmann::json* row) {
  if (!row) return "Per dataset at the first point (none in results.jsonl)";
  std::string where = text_of(row->value("point", nlohmann::json("point 0")));
  for (const auto& s : f.swept)
    if (row->contains(s.param)) where += fmt::format(", {} = {}", s.param, text_of((*row)[s.param]));
  return "Per dataset at the first point (" + where + ")";
}

// The rows of point 0, one per dataset, with every metric the scorer wrote.
Table first_point_table(const SweepFolder& f) {
  std::set<std::string> skip{"dataset", "dataset_index", "point", "point_index"};
  for (const auto& s : f.swept) skip.insert(s.param);
  std::vector<const nlohmann::json*> rows;
  for (const auto& r : f.rows)
    if (r["point_index"].get<size_t>() == 0) rows.push_back(&r);
  Table t{first_point_title(f, rows.empty() ? nullptr : rows.front()), {"dataset"}, {}};
  for (const auto* r : rows)
    for (const auto& [k, _] : r->items())
      if (!skip.count(k) && std::find(t.header.begin(), t.header.end(), k) == t.header.end()) t.header.push_back(k);
  for (const auto* r : rows) {
    std::vector<std::string> line{(*r)["dataset"].get<std::string>()};
    for (size_t c = 1; c < t.header.size(); ++c) line.push_back(text_of(r->value(t.header[c], nlohmann::json())));
    t.rows.push_back(std::move(line));
  }
  return t;
}

std::vector<std::pair<std::string, std::string>> facts(const SweepFolder& f) {
  const nlohmann::json& prov = f.summary["provenance"];
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* key : {"code_version", "host", "date", "command"})
    if (prov.contains(key)) out.emplace_back(key, text_of(prov[key]));
  if (prov.contains("libraries") && prov["libraries"].is_object()) {
    std::vector<std::string> libs;
    for (const auto& [name, version] : prov["libraries"].items()) libs.push_back(name + " " + text_of(version));
    out.emplace_back("libraries", fmt::format("{}", fmt::join(libs, ", ")));
  }
  for (const char* key : {"datasets", "points", "rows", "rows_run", "hessian_computations"})
    if (f.summary.contains(key)) out.emplace_back(key, text_of(f.summary[key]));
  if (f.summary.contains("wall_s") && f.summary["wall_s"].is_number())
    out.emplace_back("wall time", fmt::format("{:.1f} s", f.summary["wall_s"].get<double>()));
  return out;
}

}  // namespace

ReportContent report_content(const SweepFolder& f) {
  ReportContent c;
  c.title = config_string(f, "/name", std::filesystem::path(f.dir).filename().string());
  c.description = config_string(f, "/description", "");
  c.tables = experiment_tables(f, c.description.empty() ? c.title : c.description);
  c.plots = plots(f);
  c.figures = figures(f);
  c.first_point = first_point_table(f);
  c.facts = facts(f);
  c.config = f.config.dump(2);
  return c;
}

}  // namespace stenomap
