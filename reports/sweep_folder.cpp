#include "reports/sweep_folder.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "framework/sweep/sweep_runner.h"
#include "framework/util/error.h"
#include "framework/util/results.h"

namespace fs = std::filesystem;

namespace stenomap {

namespace {

std::vector<nlohmann::json> read_rows(const std::string& path) {
  if (!fs::is_regular_file(path)) throw runtime_error(path, "no such file (a sweep folder holds results.jsonl)");
  std::vector<nlohmann::json> rows = read_result_rows(path);
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (!r.is_object() || !r.contains("dataset") || !r["dataset"].is_string() || !r.contains("point_index") ||
        !r["point_index"].is_number_unsigned())
      throw runtime_error(path, fmt::format("row {} lacks a string \"dataset\" or an unsigned \"point_index\"", i + 1));
  }
  if (rows.empty()) throw runtime_error(path, "holds no rows");
  return rows;
}

std::vector<SweptParameter> swept_parameters(const nlohmann::json& config, const std::string& path) {
  const bool has_axes = config.contains("sweep") && config["sweep"].is_object() && config["sweep"].contains("axes");
  const nlohmann::json axes = has_axes ? config["sweep"]["axes"] : nlohmann::json::array();
  if (!axes.is_array()) throw runtime_error(path, "provenance.config.sweep.axes must be a list");
  std::vector<SweptParameter> out;
  for (size_t i = 0; i < axes.size(); ++i) {
    const auto& a = axes[i];
    if (!a.is_object() || !a.contains("param") || !a["param"].is_string() || !a.contains("values") || !a["values"].is_array())
      throw runtime_error(path, fmt::format("provenance.config.sweep.axes[{}] needs a string param and a list of values", i));
    out.push_back({a["param"].get<std::string>(), a["values"].get<std::vector<nlohmann::json>>()});
  }
  return out;
}

std::vector<std::string> png_figures(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::is_directory(dir / "figures")) return out;
  for (const auto& e : fs::directory_iterator(dir / "figures"))
    if (e.is_regular_file() && e.path().extension() == ".png") out.push_back("figures/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

SweepFolder read_sweep_folder(const std::string& dir) {
  if (!fs::is_directory(dir)) throw runtime_error(dir, "no such folder");
  SweepFolder f;
  f.dir = dir;
  f.rows = read_rows((fs::path(dir) / "results.jsonl").string());
  const std::string summary_path = (fs::path(dir) / "summary.json").string();
  if (!fs::is_regular_file(summary_path))
    throw runtime_error(summary_path, "no such file (stenomap sweep writes it when the sweep finishes)");
  f.summary = read_json(summary_path);
  if (!f.summary.is_object() || !f.summary.contains("provenance") || !f.summary["provenance"].is_object() ||
      !f.summary["provenance"].contains("config") || !f.summary["provenance"]["config"].is_object())
    throw runtime_error(summary_path, "expected an object with provenance.config (the resolved experiment)");
  f.config = f.summary["provenance"]["config"];
  f.swept = swept_parameters(f.config, summary_path);
  f.figures = png_figures(dir);
  const std::string froc_path = (fs::path(dir) / "froc.json").string();
  if (fs::is_regular_file(froc_path)) f.froc = read_json(froc_path);
  return f;
}

}  // namespace stenomap
