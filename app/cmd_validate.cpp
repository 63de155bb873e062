// stenomap validate <experiment.yaml>: check an experiment config without running it.
#include <fmt/format.h>

#include "app/command.h"
#include "framework/config/experiment.h"

namespace stenomap::cli {

Command validate_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("validate", "Check an experiment YAML against the schema and the plugins' parameters");
  set_example(app, "stenomap validate experiments/table3_5.yaml");
  auto path = std::make_shared<std::string>();
  auto print = std::make_shared<bool>(false);
  app->add_option("experiment", *path, "Experiment YAML file")->required();
  app->add_flag("--print", *print, "Print the resolved config (defaults filled in) as JSON");
  return {app, [=] {
            Experiment ex = load_experiment(*path);
            size_t points = 1;
            if (!ex.axes.empty()) {
              if (ex.sweep_mode == "zip") points = ex.axes.front().values.size();
              else
                for (const auto& a : ex.axes) points *= a.values.size();
            }
            if (*print) fmt::print("{}\n", ex.resolved().dump(2));
            fmt::print("{}: ok ({} dataset entries, {} sweep points, measure {})\n", *path, ex.datasets.size(), points,
                       ex.pipeline.plugin);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(validate, 13, validate_command);

}  // namespace stenomap::cli
