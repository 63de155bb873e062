#pragma once
// Result files: JSON documents and CSV tables, written atomically and stamped with
// provenance (see provenance.h).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace stenomap {

// Writes `result` with a "provenance" member built from `config`.
void write_result_json(const std::string& path, nlohmann::json result, const nlohmann::json& config);

// Writes a plain JSON document (pretty printed) atomically.
void write_json(const std::string& path, const nlohmann::json& doc);

// Reads a JSON file; a parse error names the file and the byte offset.
nlohmann::json read_json(const std::string& path);

// Rows of flat JSON objects to CSV: the columns are the union of the keys in first-seen
// order, the header on the first line and no comment lines, so that
// pandas.read_csv(path) reads it with no options.
std::string rows_to_csv(const std::vector<nlohmann::json>& rows);

// The sidecar that records what made a CSV: results.csv -> results.provenance.json.
std::string provenance_sidecar(const std::string& csv_path);

// Writes `path` (rows_to_csv) and its provenance sidecar {"provenance": {...}}.
void write_result_csv(const std::string& path, const std::vector<nlohmann::json>& rows, const nlohmann::json& config);

// One CSV cell: numbers as shortest round-trip text, strings quoted when needed.
std::string csv_cell(const nlohmann::json& v);

}  // namespace stenomap
