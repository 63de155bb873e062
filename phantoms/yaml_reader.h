#pragma once
// Typed access to a phantom spec: every failure is a usage error "file:line:col: message".
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "framework/config/yaml_reader.h"
#include "phantoms/scene.h"

namespace stenomap::phantoms {

// The framework's reader plus the geometric types of phantom specs.
class YamlReader : public stenomap::YamlReader {
 public:
  using stenomap::YamlReader::YamlReader;

  Vec3 vec3(const YAML::Node& n, const std::string& key) const;
  // A scalar (both values equal) or a two-element list [start, end].
  std::array<double, 2> pair(const YAML::Node& n, const std::string& key, std::optional<double> lo = {}) const;
};

}  // namespace stenomap::phantoms
