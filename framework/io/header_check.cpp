#include "framework/io/header_check.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"

namespace stenomap {
namespace {

constexpr long long kMaxSize = 2147483647LL;

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  return s;
}

// Whitespace-separated numbers; false when a word is not a number.
bool numbers(const std::string& text, std::vector<double>& out) {
  std::istringstream in(text);
  out.clear();
  for (std::string w; in >> w;) {
    if (w == "nan" || w == "NaN") {
      out.push_back(NAN);
      continue;
    }
    size_t used = 0;
    try {
      out.push_back(std::stod(w, &used));
    } catch (const std::exception&) {
      return false;
    }
    if (used != w.size()) return false;
  }
  return true;
}

int dimension(const std::string& path, const std::string& key, const std::string& value) {
  std::vector<double> v;
  if (!numbers(value, v) || v.size() != 1 || v[0] != std::floor(v[0]) || v[0] < 2 || v[0] > 4)
    throw runtime_error(path, fmt::format("header {} = '{}': expected an integer from 2 to 4", key, value));
  return static_cast<int>(v[0]);
}

void sizes(const std::string& path, const std::string& key, const std::string& value, int n) {
  std::vector<double> v;
  bool ok = numbers(value, v) && static_cast<int>(v.size()) == n;
  for (double x : v) ok = ok && x == std::floor(x) && x >= 1 && x <= kMaxSize;
  if (!ok) throw runtime_error(path, fmt::format("header {} = '{}': expected {} integers from 1 to {}", key, value, n, kMaxSize));
}

// `count` finite numbers (any sign): positions, directions.
void finite_numbers(const std::string& path, const std::string& key, const std::string& value, size_t count) {
  std::vector<double> v;
  bool ok = numbers(value, v) && v.size() == count;
  for (double x : v) ok = ok && std::isfinite(x);
  if (!ok) throw runtime_error(path, fmt::format("header {} = '{}': expected {} finite numbers", key, value, count));
}

void spacings(const std::string& path, const std::string& key, const std::string& value, int n, bool nan_allowed) {
  std::vector<double> v;
  bool ok = numbers(value, v) && static_cast<int>(v.size()) == n;
  for (double x : v) ok = ok && ((nan_allowed && std::isnan(x)) || (std::isfinite(x) && x > 0));
  if (!ok) throw runtime_error(path, fmt::format("header {} = '{}': expected {} finite numbers > 0", key, value, n));
}

// The header's lines up to `stop` (true: the header ended; its line is kept last),
// within the limits. `ended` says whether a line stopped it.
std::vector<std::string> header_lines(const std::string& path, bool (*stop)(const std::string&), bool* ended = nullptr) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  size_t bytes = 0;
  if (ended) *ended = false;
  for (std::string line; std::getline(in, line);) {
    bytes += line.size() + 1;
    if (bytes > kMaxHeaderBytes || lines.size() >= kMaxHeaderLines)
      throw runtime_error(path, fmt::format("header longer than {} bytes or {} lines: not an image header", kMaxHeaderBytes,
                                            kMaxHeaderLines));
    line = trim(line);
    if (stop(line)) {
      if (ended) *ended = true, lines.push_back(line);
      return lines;
    }
    lines.push_back(line);
  }
  return lines;
}

void check_metaimage(const std::string& path) {
  bool ended = false;
  const auto lines = header_lines(path, [](const std::string& l) { return l.rfind("ElementDataFile", 0) == 0; }, &ended);
  // MetaIO prints its own lines to the console for a header it cannot parse, then fails
  // without saying what: every field it requires or parses as numbers is checked here.
  if (!ended) throw runtime_error(path, "header has no ElementDataFile line: expected 'ElementDataFile = LOCAL' (or a data file) to end it");
  std::map<std::string, std::string> kv;
  for (const auto& l : lines) {
    if (l.empty()) continue;
    const auto eq = l.find('=');
    if (eq == std::string::npos) throw runtime_error(path, fmt::format("header line '{}': expected 'Key = value'", l.substr(0, 60)));
    kv[trim(l.substr(0, eq))] = trim(l.substr(eq + 1));
  }
  if (!kv.count("NDims")) throw runtime_error(path, "header has no NDims: expected a MetaImage header (NDims = 3, ...)");
  const int n = dimension(path, "NDims", kv["NDims"]);
  if (!kv.count("DimSize")) throw runtime_error(path, "header has no DimSize: expected NDims sizes");
  sizes(path, "DimSize", kv["DimSize"], n);
  if (!kv.count("ElementType")) throw runtime_error(path, "header has no ElementType: expected e.g. MET_SHORT or MET_FLOAT");
  for (const char* key : {"ElementSpacing", "ElementSize"})
    if (kv.count(key)) spacings(path, key, kv[key], n, false);
  for (const char* key : {"Offset", "Position", "Origin", "CenterOfRotation"})
    if (kv.count(key)) finite_numbers(path, key, kv[key], static_cast<size_t>(n));
  for (const char* key : {"TransformMatrix", "Rotation", "Orientation"})
    if (kv.count(key)) finite_numbers(path, key, kv[key], static_cast<size_t>(n * n));
  if (kv.count("CompressedDataSize")) {
    std::vector<double> v;
    if (!numbers(kv["CompressedDataSize"], v) || v.size() != 1 || !(v[0] >= 0) || v[0] != std::floor(v[0]))
      throw runtime_error(path, fmt::format("header CompressedDataSize = '{}': expected a byte count", kv["CompressedDataSize"]));
  }
  // The data: LOCAL (after the header), LIST or a numbered pattern (%d), or a file beside it.
  const std::string data = kv["ElementDataFile"];
  if (data != "LOCAL" && data != "LIST" && data.find('%') == std::string::npos && data.rfind("LIST ", 0) != 0) {
    const std::filesystem::path file = std::filesystem::path(path).parent_path() / data;
    if (data.empty() || !is_regular_file_path(file))
      throw runtime_error(path, fmt::format("header ElementDataFile = '{}': expected LOCAL or a data file beside the header, found none",
                                            data));
  }
}

void check_nrrd(const std::string& path) {
  const auto lines = header_lines(path, [](const std::string& l) { return l.empty(); });
  if (lines.empty() || lines[0].rfind("NRRD000", 0) != 0)
    throw runtime_error(path, "header does not begin with NRRD000n: expected a NRRD header");
  std::map<std::string, std::string> kv;
  for (size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty() || lines[i][0] == '#') continue;
    const auto colon = lines[i].find(':');
    if (colon == std::string::npos || lines[i].compare(colon, 2, ":=") == 0) continue;
    kv[trim(lines[i].substr(0, colon))] = trim(lines[i].substr(colon + 1));
  }
  if (!kv.count("dimension")) throw runtime_error(path, "header has no dimension: field");
  const int n = dimension(path, "dimension", kv["dimension"]);
  if (!kv.count("sizes")) throw runtime_error(path, "header has no sizes: field");
  sizes(path, "sizes", kv["sizes"], n);
  if (kv.count("spacings")) spacings(path, "spacings", kv["spacings"], n, true);
}

}  // namespace

void check_image_header(const std::string& path) {
  const std::string ext = full_extension(path);
  if (ext == ".mha" || ext == ".mhd") check_metaimage(path);
  if (ext == ".nrrd" || ext == ".nhdr") check_nrrd(path);
}

}  // namespace stenomap
