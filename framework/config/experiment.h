#pragma once
// Experiment configs (YAML). Top-level schema, every key optional but `datasets` and
// `pipeline`:
//
//   name: table3_5                 # string, used in reports
//   description: ...               # string
//   seed: 1                        # int, phantom noise and k-means seeds
//   datasets:                      # list; each item one of
//     - suite: test9               #   a phantom suite or built-in phantom (registry)
//     - phantom: three_stenoses
//     - image: data/*.mha          #   real CT: a path or glob, with optional
//       truth: "{stem}.truth.mha"  #   truth/segments/grades patterns ({stem}, {dir})
//       segments: "{stem}.segments.mha"
//       grades: "{stem}.json"
//   pipeline:
//     measure: stenosis_map        # a registered measure plugin
//     params: {T_noise: 0.0035}    # checked against that plugin's declared parameters
//   sweep:
//     mode: grid                   # grid (all combinations) or zip (element-wise)
//     axes:
//       - param: vessel_window     # a pipeline parameter, or scoring.<name>
//         values: [9, 11, 13, 15]  # or from/to/step
//   scoring:
//     scorer: regions              # a registered scorer plugin
//     params: {threshold: 0.5}
//   outputs:
//     table: {column: vessel_window, rows: [E_FP, E_FN]}
//     save_maps: false
//     report: true
//
// Errors are reported as usage errors "file:line:col: message".
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/registry/parameter.h"

namespace stenomap {

struct DatasetSpec {
  std::string source;  // "suite", "phantom" or "image"
  std::string name;    // suite/phantom name, or the image path or glob
  std::string truth, segments, grades;  // patterns for "image"
};

struct PluginUse {
  std::string plugin;
  ParamSet params;
};

struct SweepAxis {
  std::string target;  // "pipeline" or "scoring"
  std::string param;
  std::vector<ParamValue> values;
};

struct ExperimentOutputs {
  std::string table_column;  // the swept parameter that gives the table's columns
  std::vector<std::string> table_rows{"E_FP", "E_FN"};
  bool save_maps = false;
  bool report = true;
};

struct Experiment {
  std::string path, name, description;
  int64_t seed = 1;
  std::vector<DatasetSpec> datasets;
  PluginUse pipeline;
  bool has_scoring = false;
  PluginUse scoring;
  std::string sweep_mode = "grid";
  std::vector<SweepAxis> axes;
  ExperimentOutputs outputs;

  nlohmann::json resolved() const;  // the config with every default filled in
};

// Loads and validates; throws a usage error "file:line:col: message" on any problem.
Experiment load_experiment(const std::string& path);
// Same, from text (tests); `name` stands for the file in messages.
Experiment parse_experiment(const std::string& text, const std::string& name);

}  // namespace stenomap
