#pragma once
// Typed reading of YAML files whose every error names the place: each failure is a
// usage error "file:line:col: message". Experiment configs, phantom specs and
// exploration configs all read through it (extending it with their own types).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "framework/registry/parameter.h"

namespace stenomap {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  // Parses `text`; a syntax error is "file:line:col: YAML syntax error: ...".
  YAML::Node parse(const std::string& text) const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;
  // Runs `parse`; a yaml-cpp error it lets out (a list or map where a name or number
  // belongs: a bad conversion) becomes "file:line:col: <yaml-cpp's message>", a usage
  // error like every other, not an internal one (found by tests/fuzz/fuzz_experiment).
  template <class F>
  auto guard(F&& parse) const -> decltype(parse()) {
    try {
      return parse();
    } catch (const YAML::Exception& e) {
      fail_at(e.mark, "YAML: " + e.msg);
    }
  }
  [[noreturn]] void fail_at(const YAML::Mark& m, const std::string& message) const;
  // A map whose keys are all in `allowed` (an unknown key names the closest one).
  void keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed) const;
  void require(const YAML::Node& map, const std::string& key, const std::string& where) const;

  std::string text(const YAML::Node& n, const std::string& key) const;
  double number(const YAML::Node& n, const std::string& key, std::optional<double> lo = {},
                std::optional<double> hi = {}) const;
  int64_t integer(const YAML::Node& n, const std::string& key, std::optional<int64_t> lo = {},
                  std::optional<int64_t> hi = {}) const;
  bool boolean(const YAML::Node& n, const std::string& key) const;
  std::string choice(const YAML::Node& n, const std::string& key, const std::vector<std::string>& choices) const;
  // A list of exactly `count` numbers.
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, size_t count) const;
  std::vector<std::string> texts(const YAML::Node& n, const std::string& key) const;
  // A plugin parameter, typed and range-checked by its declaration.
  ParamValue param(const ParamSpec& spec, const YAML::Node& n) const;

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace stenomap
