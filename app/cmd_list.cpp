// stenomap list [measures|tf|phantoms|scorers]: the registered plugins and their parameters.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "app/command.h"
#include "framework/registry/registry.h"

namespace stenomap::cli {

namespace {

std::string range_of(const ParamSpec& s) {
  if (s.type == ParamType::Choice) return fmt::format("{}", fmt::join(s.choices, "|"));
  if (s.min && s.max) return fmt::format("[{:g}, {:g}]", *s.min, *s.max);
  if (s.min) return fmt::format(">= {:g}", *s.min);
  if (s.max) return fmt::format("<= {:g}", *s.max);
  return "";
}

void print_kind(PluginKind kind) {
  auto plugins = Registry::instance().list(kind);
  fmt::print("{} ({})\n", to_string(kind), plugins.size());
  for (const PluginInfo* p : plugins) {
    fmt::print("  {:<18} {}\n", p->name, p->doc);
    if (!p->inputs.empty()) fmt::print("      reads: {}\n", fmt::join(p->inputs, ", "));
    for (const auto& s : p->params)
      fmt::print("      {:<18} {:<10} {:<12} {:<16} {:<7} {}\n", s.name, to_string(s.type), format_param(s.default_value),
                 range_of(s), s.unit, s.doc);
  }
}

}  // namespace

Command list_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("list", "List registered plugins (measures, tf, phantoms, scorers) and their parameters");
  set_example(app, "stenomap list measures");
  auto kind = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  app->add_option("kind", *kind, "measures, tf, phantoms or scorers (default: all)")
      ->check(CLI::IsMember({"measures", "measure", "tf", "phantoms", "phantom", "scorers", "scorer"}));
  app->add_flag("--json", *json, "Print the declarations as JSON");
  return {app, [=] {
            std::vector<PluginKind> kinds{PluginKind::Measure, PluginKind::TransferFunction, PluginKind::Phantom,
                                          PluginKind::Scorer};
            if (!kind->empty()) kinds = {plugin_kind_from_string(*kind)};
            if (*json) {
              nlohmann::json j;
              for (auto k : kinds)
                for (const PluginInfo* p : Registry::instance().list(k)) {
                  nlohmann::json params = nlohmann::json::array();
                  for (const auto& s : p->params) {
                    nlohmann::json e{{"name", s.name}, {"type", to_string(s.type)}, {"default", param_to_json(s.default_value)},
                                     {"unit", s.unit}, {"doc", s.doc}};
                    if (s.min) e["min"] = *s.min;
                    if (s.max) e["max"] = *s.max;
                    if (!s.choices.empty()) e["choices"] = s.choices;
                    params.push_back(e);
                  }
                  j[to_string(k)].push_back({{"name", p->name}, {"doc", p->doc}, {"params", params}, {"inputs", p->inputs}});
                }
              fmt::print("{}\n", j.dump(2));
              return 0;
            }
            for (size_t i = 0; i < kinds.size(); ++i) {
              if (i) fmt::print("\n");
              print_kind(kinds[i]);
            }
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(list, 12, list_command);

}  // namespace stenomap::cli
