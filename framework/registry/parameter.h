#pragma once
// Declared plugin parameters. A plugin states each parameter once (name, type,
// default, range or choices, unit, one-line doc); `stenomap list`, YAML configs,
// `--set key=value` overrides and validation all read that one declaration.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace stenomap {

enum class ParamType { Bool, Int, Float, String, Choice, FloatList };
const char* to_string(ParamType t);

using ParamValue = std::variant<bool, int64_t, double, std::string, std::vector<double>>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Float;
  ParamValue default_value;
  std::optional<double> min, max;      // inclusive bounds for Int, Float and each FloatList element
  std::vector<std::string> choices;    // for Choice
  std::string unit;                    // "mm", "voxels", "HU", "" for none
  std::string doc;                     // one line
};

// Builders that keep declarations short and typed.
ParamSpec float_param(std::string name, double def, std::optional<double> lo, std::optional<double> hi,
                      std::string unit, std::string doc);
ParamSpec int_param(std::string name, int64_t def, std::optional<double> lo, std::optional<double> hi,
                    std::string unit, std::string doc);
ParamSpec bool_param(std::string name, bool def, std::string doc);
ParamSpec choice_param(std::string name, std::string def, std::vector<std::string> choices, std::string doc);
ParamSpec string_param(std::string name, std::string def, std::string doc);
ParamSpec float_list_param(std::string name, std::vector<double> def, std::optional<double> lo,
                           std::optional<double> hi, std::string unit, std::string doc);

using ParamSchema = std::vector<ParamSpec>;

// Why a value was refused; the caller adds where it came from (file:line:col, --set).
struct ParamProblem {
  std::string key, message;
};

// Parses text (from --set or a YAML scalar) as the spec's type and checks its range.
// FloatList accepts "1,2,3" and "[1, 2, 3]". Throws ParamProblem.
ParamValue parse_param(const ParamSpec& spec, const std::string& text);
// Range and choice checks on an already typed value. Throws ParamProblem.
void check_param(const ParamSpec& spec, const ParamValue& v);
std::string format_param(const ParamValue& v);
nlohmann::json param_to_json(const ParamValue& v);

// A resolved parameter set: every declared parameter has a value.
class ParamSet {
 public:
  ParamSet() = default;
  explicit ParamSet(const ParamSchema& schema);  // defaults

  // Sets `key` from text, checking it against the schema. Throws ParamProblem for an
  // unknown key (with the closest declared name as a hint) or a bad value.
  void set_text(const std::string& key, const std::string& text);
  void set(const std::string& key, const ParamValue& v);
  // "key=value"; throws ParamProblem.
  void apply_assignment(const std::string& assignment);

  bool has(const std::string& key) const;
  double get_float(const std::string& key) const;
  int64_t get_int(const std::string& key) const;
  bool get_bool(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;
  const std::vector<double>& get_floats(const std::string& key) const;

  const ParamSchema& schema() const { return schema_; }
  const std::vector<std::pair<std::string, ParamValue>>& values() const { return values_; }
  nlohmann::json to_json() const;

 private:
  const ParamSpec& spec(const std::string& key) const;
  const ParamValue& value(const std::string& key) const;
  ParamSchema schema_;
  std::vector<std::pair<std::string, ParamValue>> values_;
};

// Edit distance hint: the candidate closest to `name`, or "" when none is close.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace stenomap
