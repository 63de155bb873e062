#include "eval/segment_grades.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/util/error.h"
#include "framework/util/results.h"

namespace stenomap::eval {

namespace {

int segment_id(const nlohmann::json& v, const std::string& source, const std::string& where) {
  if (v.is_number_integer() && v.get<int64_t>() > 0 && v.get<int64_t>() <= std::numeric_limits<uint16_t>::max())
    return v.get<int>();
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    size_t used = 0;
    try {
      const long id = std::stol(s, &used);
      if (used == s.size() && id > 0 && id <= std::numeric_limits<uint16_t>::max()) return static_cast<int>(id);
    } catch (const std::exception&) {
    }
  }
  throw runtime_error(source, fmt::format("{}: expected a segment id 1..65535, got {}", where, v.dump()));
}

double grade(const nlohmann::json& v, const std::string& source, const std::string& where) {
  if (!v.is_number() || !(v.get<double>() >= 0 && v.get<double>() <= 100))
    throw runtime_error(source, fmt::format("{}: expected a grade in percent (0..100), got {}", where, v.dump()));
  return v.get<double>();
}

}  // namespace

SegmentGrades parse_segment_grades(const nlohmann::json& doc, const std::string& source) {
  SegmentGrades g;
  if (doc.is_object() && doc.contains("segments")) {
    const auto& list = doc["segments"];
    if (!list.is_array()) throw runtime_error(source, "'segments' must be a list of {id, name, reference_grade}");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string where = fmt::format("segments[{}]", i);
      const auto& e = list[i];
      if (!e.is_object() || !e.contains("id"))
        throw runtime_error(source, where + ": expected an object with 'id' and 'reference_grade'");
      const char* key = e.contains("reference_grade") ? "reference_grade" : "reference_grade_percent";
      if (!e.contains(key)) continue;  // an ungraded segment is not scored
      SegmentGrade s{segment_id(e["id"], source, where + ".id"), "", grade(e[key], source, where + "." + key)};
      if (e.contains("name") && e["name"].is_string()) s.name = e["name"].get<std::string>();
      g.segments.push_back(s);
    }
    if (g.segments.empty() && !list.empty())
      throw runtime_error(source, "no entry of 'segments' has a 'reference_grade' (or 'reference_grade_percent')");
  } else if (doc.is_object()) {
    for (const auto& [key, value] : doc.items())
      g.segments.push_back({segment_id(nlohmann::json(key), source, "key '" + key + "'"), "", grade(value, source, "'" + key + "'")});
  } else {
    throw runtime_error(source, "expected {\"segments\": [...]} or an object mapping segment id to grade");
  }
  std::sort(g.segments.begin(), g.segments.end(), [](auto& a, auto& b) { return a.id < b.id; });
  for (size_t i = 1; i < g.segments.size(); ++i)
    if (g.segments[i].id == g.segments[i - 1].id)
      throw runtime_error(source, fmt::format("segment {} is graded twice", g.segments[i].id));
  return g;
}

SegmentGrades read_segment_grades(const std::string& path) { return parse_segment_grades(read_json(path), path); }

}  // namespace stenomap::eval
