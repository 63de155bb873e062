#pragma once
// Typed access to a YAML spec with errors that name the place: every failure is a
// usage error "file:line:col: message".
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "phantoms/scene.h"

namespace stenomap::phantoms {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;
  // A map whose keys are all in `allowed` (an unknown key names the closest one).
  void keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed) const;
  void require(const YAML::Node& map, const std::string& key, const std::string& where) const;

  std::string text(const YAML::Node& n, const std::string& key) const;
  double number(const YAML::Node& n, const std::string& key, std::optional<double> lo = {},
                std::optional<double> hi = {}) const;
  int64_t integer(const YAML::Node& n, const std::string& key, int64_t lo, int64_t hi) const;
  Vec3 vec3(const YAML::Node& n, const std::string& key) const;
  // A scalar (both values equal) or a two-element list [start, end].
  std::array<double, 2> pair(const YAML::Node& n, const std::string& key, std::optional<double> lo = {}) const;
  // One of `choices`.
  std::string choice(const YAML::Node& n, const std::string& key, const std::vector<std::string>& choices) const;

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace stenomap::phantoms
