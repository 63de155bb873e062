#include "phantoms/yaml_reader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "framework/registry/parameter.h"
#include "framework/util/error.h"

namespace stenomap::phantoms {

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

}  // namespace stenomap::phantoms
