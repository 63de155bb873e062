#include "phantoms/yaml_reader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "framework/registry/parameter.h"
#include "framework/util/error.h"

namespace stenomap::phantoms {

void YamlReader::fail(const YAML::Node& at, const std::string& message) const {
  const YAML::Mark m = at.Mark();
  if (m.is_null()) throw usage_error(file_, message);
  throw usage_error(fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1), message);
}

void YamlReader::keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) fail(node, fmt::format("{} must be a map", where));
  for (const auto& kv : node) {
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

int64_t YamlReader::integer(const YAML::Node& n, const std::string& key, int64_t lo, int64_t hi) const {
  const double v = number(n, key, double(lo), double(hi));
  if (v != static_cast<double>(static_cast<int64_t>(v))) fail(n, fmt::format("'{}' must be an integer, got {}", key, n.Scalar()));
  return static_cast<int64_t>(v);
}

Vec3 YamlReader::vec3(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence() || n.size() != 3) fail(n, fmt::format("'{}' must be a list of three numbers [x, y, z]", key));
  return Vec3(number(n[0], key), number(n[1], key), number(n[2], key));
}

std::array<double, 2> YamlReader::pair(const YAML::Node& n, const std::string& key, std::optional<double> lo) const {
  if (n.IsScalar()) {
    double v = number(n, key, lo);
    return {v, v};
  }
  if (!n.IsSequence() || n.size() != 2) fail(n, fmt::format("'{}' must be a number or a list [start, end]", key));
  return {number(n[0], key, lo), number(n[1], key, lo)};
}

std::string YamlReader::choice(const YAML::Node& n, const std::string& key, const std::vector<std::string>& choices) const {
  const std::string s = text(n, key);
  if (std::find(choices.begin(), choices.end(), s) == choices.end())
    fail(n, fmt::format("'{}' must be one of {}, got '{}'", key, fmt::join(choices, ", "), s));
  return s;
}

}  // namespace stenomap::phantoms
