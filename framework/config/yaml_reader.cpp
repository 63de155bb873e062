#include "framework/config/yaml_reader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "framework/util/error.h"

namespace stenomap {

YAML::Node YamlReader::parse(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw usage_error(fmt::format("{}:{}:{}", file_, e.mark.line + 1, e.mark.column + 1), "YAML syntax error: " + e.msg);
  }
}

void YamlReader::fail(const YAML::Node& at, const std::string& message) const { fail_at(at.Mark(), message); }

void YamlReader::fail_at(const YAML::Mark& m, const std::string& message) const {
  if (m.is_null()) throw usage_error(file_, message);
  throw usage_error(fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1), message);
}

void YamlReader::keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) fail(node, fmt::format("{} must be a map", where));
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) fail(kv.first, fmt::format("a key of {} must be a plain name, not a list or map", where));
    const std::string k = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    const std::string hint = closest_name(k, allowed);
    fail(kv.first, fmt::format("unknown key '{}' in {}{}", k, where,
                               hint.empty() ? fmt::format(" (expected one of {})", fmt::join(allowed, ", "))
                                            : fmt::format(" (did you mean '{}'?)", hint)));
  }
}

void YamlReader::require(const YAML::Node& map, const std::string& key, const std::string& where) const {
  if (!map[key]) fail(map, fmt::format("{} needs '{}'", where, key));
}

std::string YamlReader::text(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, fmt::format("'{}' must be a single value", key));
  return n.Scalar();
}

double YamlReader::number(const YAML::Node& n, const std::string& key, std::optional<double> lo,
                          std::optional<double> hi) const {
  const std::string s = text(n, key);
  double v = 0;
  try {
    size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    fail(n, fmt::format("'{}' must be a number, got '{}'", key, s));
  }
  if ((lo && v < *lo) || (hi && v > *hi))
    fail(n, fmt::format("'{}' must be in [{}, {}], got {}", key, lo ? fmt::format("{:g}", *lo) : "-inf",
                        hi ? fmt::format("{:g}", *hi) : "inf", s));
  return v;
}

int64_t YamlReader::integer(const YAML::Node& n, const std::string& key, std::optional<int64_t> lo,
                            std::optional<int64_t> hi) const {
  const std::string s = text(n, key);
  int64_t v = 0;
  try {
    size_t used = 0;
    v = std::stoll(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    fail(n, fmt::format("'{}' must be an integer, got '{}'", key, s));
  }
  if ((lo && v < *lo) || (hi && v > *hi))
    fail(n, fmt::format("'{}' must be in [{}, {}], got {}", key, lo ? std::to_string(*lo) : "-inf",
                        hi ? std::to_string(*hi) : "inf", s));
  return v;
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& key) const {
  const std::string s = text(n, key);
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(n, fmt::format("'{}' must be true or false, got '{}'", key, s));
}

std::string YamlReader::choice(const YAML::Node& n, const std::string& key, const std::vector<std::string>& choices) const {
  const std::string s = text(n, key);
  if (std::find(choices.begin(), choices.end(), s) == choices.end())
    fail(n, fmt::format("'{}' must be one of {}, got '{}'", key, fmt::join(choices, ", "), s));
  return s;
}

std::vector<double> YamlReader::numbers(const YAML::Node& n, const std::string& key, size_t count) const {
  if (!n.IsSequence() || n.size() != count) fail(n, fmt::format("'{}' must be a list of {} numbers", key, count));
  std::vector<double> out;
  for (const auto& e : n) out.push_back(number(e, key));
  return out;
}

std::vector<std::string> YamlReader::texts(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence()) fail(n, fmt::format("'{}' must be a list", key));
  std::vector<std::string> out;
  for (const auto& e : n) out.push_back(text(e, key));
  return out;
}

ParamValue YamlReader::param(const ParamSpec& spec, const YAML::Node& n) const {
  try {
    if (n.IsSequence()) {
      if (spec.type != ParamType::FloatList) fail(n, fmt::format("'{}' must be a {}, not a list", spec.name, to_string(spec.type)));
      std::string joined;
      for (size_t i = 0; i < n.size(); ++i) joined += (i ? "," : "") + text(n[i], spec.name);
      return parse_param(spec, joined);
    }
    return parse_param(spec, text(n, spec.name));
  } catch (const ParamProblem& p) {
    fail(n, fmt::format("{}: {}", p.key, p.message));
  }
}

}  // namespace stenomap
