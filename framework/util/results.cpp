#include "framework/util/results.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"
#include "framework/util/provenance.h"

namespace stenomap {

void write_json(const std::string& path, const nlohmann::json& doc) { write_text_atomically(path, doc.dump(2) + "\n"); }

void write_result_json(const std::string& path, nlohmann::json result, const nlohmann::json& config) {
  result["provenance"] = provenance(config);
  write_json(path, result);
}

nlohmann::json read_json(const std::string& path) {
  if (!is_regular_file_path(path)) throw runtime_error(path, "no such file");
  std::ifstream in(path);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw runtime_error(path, fmt::format("invalid JSON at byte {}", e.byte));
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    throw runtime_error(path, fmt::format("invalid JSON: {}", e.what()));
  }
}

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  if (v.is_number_float()) return fmt::format("{}", v.get<double>());
  if (v.is_structured()) return csv_cell(nlohmann::json(v.dump()));
  return v.dump();
}

std::string rows_to_csv(const std::vector<nlohmann::json>& rows) {
  std::vector<std::string> columns;
  for (const auto& r : rows)
    for (const auto& [k, _] : r.items())
      if (std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
  std::ostringstream out;
  for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << csv_cell(columns[i]);
  out << "\n";
  for (const auto& r : rows) {
    for (size_t i = 0; i < columns.size(); ++i) {
      if (i) out << ",";
      if (r.contains(columns[i])) out << csv_cell(r[columns[i]]);
    }
    out << "\n";
  }
  return out.str();
}

std::string provenance_sidecar(const std::string& csv_path) {
  std::filesystem::path p(csv_path);
  return (p.parent_path() / (p.stem().string() + ".provenance.json")).string();
}

void write_result_csv(const std::string& path, const std::vector<nlohmann::json>& rows, const nlohmann::json& config) {
  write_json(provenance_sidecar(path), {{"provenance", provenance(config)}});
  write_text_atomically(path, rows_to_csv(rows));
}

}  // namespace stenomap
