#include "framework/registry/parameter.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace stenomap {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Float: return "float";
    case ParamType::String: return "string";
    case ParamType::Choice: return "choice";
    case ParamType::FloatList: return "float list";
  }
  return "?";
}

ParamSpec float_param(std::string name, double def, std::optional<double> lo, std::optional<double> hi,
                      std::string unit, std::string doc) {
  return {std::move(name), ParamType::Float, def, lo, hi, {}, std::move(unit), std::move(doc)};
}
ParamSpec int_param(std::string name, int64_t def, std::optional<double> lo, std::optional<double> hi,
                    std::string unit, std::string doc) {
  return {std::move(name), ParamType::Int, def, lo, hi, {}, std::move(unit), std::move(doc)};
}
ParamSpec bool_param(std::string name, bool def, std::string doc) {
  return {std::move(name), ParamType::Bool, def, {}, {}, {}, "", std::move(doc)};
}
ParamSpec choice_param(std::string name, std::string def, std::vector<std::string> choices, std::string doc) {
  return {std::move(name), ParamType::Choice, std::move(def), {}, {}, std::move(choices), "", std::move(doc)};
}
ParamSpec string_param(std::string name, std::string def, std::string doc) {
  return {std::move(name), ParamType::String, std::move(def), {}, {}, {}, "", std::move(doc)};
}
ParamSpec float_list_param(std::string name, std::vector<double> def, std::optional<double> lo,
                           std::optional<double> hi, std::string unit, std::string doc) {
  return {std::move(name), ParamType::FloatList, std::move(def), lo, hi, {}, std::move(unit), std::move(doc)};
}

namespace {

std::string trim(std::string s) {
  auto b = s.find_first_not_of(" \t\r\n");
  auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::optional<double> to_double(const std::string& text) {
  std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  double v = 0;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string range_text(const ParamSpec& s) {
  if (s.min && s.max) return fmt::format("[{:g}, {:g}]", *s.min, *s.max);
  if (s.min) return fmt::format(">= {:g}", *s.min);
  if (s.max) return fmt::format("<= {:g}", *s.max);
  return "any";
}

void check_range(const ParamSpec& s, double v) {
  if ((s.min && v < *s.min) || (s.max && v > *s.max))
    throw ParamProblem{s.name, fmt::format("value {:g} is out of range, expected {}", v, range_text(s))};
}

}  // namespace

void check_param(const ParamSpec& s, const ParamValue& v) {
  switch (s.type) {
    case ParamType::Int: check_range(s, static_cast<double>(std::get<int64_t>(v))); break;
    case ParamType::Float: check_range(s, std::get<double>(v)); break;
    case ParamType::FloatList:
      for (double x : std::get<std::vector<double>>(v)) check_range(s, x);
      break;
    case ParamType::Choice: {
      const auto& c = std::get<std::string>(v);
      if (std::find(s.choices.begin(), s.choices.end(), c) == s.choices.end())
        throw ParamProblem{s.name, fmt::format("'{}' is not one of {}", c, fmt::join(s.choices, ", "))};
      break;
    }
    default: break;
  }
}

ParamValue parse_param(const ParamSpec& s, const std::string& raw) {
  std::string text = trim(raw);
  ParamValue v;
  switch (s.type) {
    case ParamType::Bool:
      if (text == "true" || text == "1" || text == "yes" || text == "on") v = true;
      else if (text == "false" || text == "0" || text == "no" || text == "off") v = false;
      else throw ParamProblem{s.name, fmt::format("'{}' is not a bool, expected true or false", text)};
      break;
    case ParamType::Int: {
      auto d = to_double(text);
      if (!d || std::floor(*d) != *d) throw ParamProblem{s.name, fmt::format("'{}' is not an integer", text)};
      v = static_cast<int64_t>(*d);
      break;
    }
    case ParamType::Float: {
      auto d = to_double(text);
      if (!d) throw ParamProblem{s.name, fmt::format("'{}' is not a number", text)};
      v = *d;
      break;
    }
    case ParamType::String:
    case ParamType::Choice: v = text; break;
    case ParamType::FloatList: {
      if (!text.empty() && text.front() == '[' && text.back() == ']') text = text.substr(1, text.size() - 2);
      std::vector<double> list;
      size_t start = 0;
      while (start <= text.size() && !trim(text).empty()) {
        size_t comma = text.find(',', start);
        std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        auto d = to_double(item);
        if (!d) throw ParamProblem{s.name, fmt::format("'{}' is not a number (expected a list like 1,2,3)", trim(item))};
        list.push_back(*d);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      if (list.empty()) throw ParamProblem{s.name, "expected a non-empty list of numbers"};
      v = std::move(list);
      break;
    }
  }
  check_param(s, v);
  return v;
}

std::string format_param(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using X = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<X, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<X, int64_t>) return std::to_string(x);
        else if constexpr (std::is_same_v<X, double>) return fmt::format("{:g}", x);
        else if constexpr (std::is_same_v<X, std::string>) return x;
        else return fmt::format("[{:g}]", fmt::join(x, ", "));
      },
      v);
}

nlohmann::json param_to_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

ParamSet::ParamSet(const ParamSchema& schema) : schema_(schema) {
  for (const auto& s : schema_) values_.emplace_back(s.name, s.default_value);
}

const ParamSpec& ParamSet::spec(const std::string& key) const {
  for (const auto& s : schema_)
    if (s.name == key) return s;
  std::vector<std::string> names;
  for (const auto& s : schema_) names.push_back(s.name);
  std::string hint = closest_name(key, names);
  throw ParamProblem{key, hint.empty() ? "unknown parameter" : fmt::format("unknown parameter (did you mean '{}'?)", hint)};
}

const ParamValue& ParamSet::value(const std::string& key) const {
  for (const auto& [k, v] : values_)
    if (k == key) return v;
  throw ParamProblem{key, "parameter not declared by this plugin"};
}

bool ParamSet::has(const std::string& key) const {
  return std::any_of(values_.begin(), values_.end(), [&](const auto& kv) { return kv.first == key; });
}

void ParamSet::set_text(const std::string& key, const std::string& text) { set(key, parse_param(spec(key), text)); }

void ParamSet::set(const std::string& key, const ParamValue& v) {
  const ParamSpec& s = spec(key);
  ParamValue typed = v;
  // Accept an integer where a float is declared and a number where a list is.
  if (s.type == ParamType::Float && std::holds_alternative<int64_t>(v)) typed = static_cast<double>(std::get<int64_t>(v));
  if (s.type == ParamType::FloatList && std::holds_alternative<double>(v)) typed = std::vector<double>{std::get<double>(v)};
  if (s.type == ParamType::Choice && std::holds_alternative<std::string>(v)) typed = v;
  if (typed.index() != s.default_value.index())
    throw ParamProblem{key, fmt::format("wrong type, expected {}", to_string(s.type))};
  check_param(s, typed);
  for (auto& [k, val] : values_)
    if (k == key) val = typed;
}

void ParamSet::apply_assignment(const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw ParamProblem{assignment, "expected key=value"};
  set_text(assignment.substr(0, eq), assignment.substr(eq + 1));
}

double ParamSet::get_float(const std::string& key) const {
  const auto& v = value(key);
  if (auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}
int64_t ParamSet::get_int(const std::string& key) const { return std::get<int64_t>(value(key)); }
bool ParamSet::get_bool(const std::string& key) const { return std::get<bool>(value(key)); }
const std::string& ParamSet::get_string(const std::string& key) const { return std::get<std::string>(value(key)); }
const std::vector<double>& ParamSet::get_floats(const std::string& key) const {
  return std::get<std::vector<double>>(value(key));
}

nlohmann::json ParamSet::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : values_) j[k] = param_to_json(v);
  return j;
}

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (std::tolower(a[i - 1]) != std::tolower(b[j - 1]))});
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::string best;
  size_t best_d = std::max<size_t>(3, name.size() / 2) + 1;
  for (const auto& c : candidates) {
    size_t d = distance(name, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

}  // namespace stenomap
