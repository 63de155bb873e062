#pragma once
// A CLI subcommand: each file adds one to the app and returns how to run it. The CLI is
// a thin layer: parse options, call the libraries, print or write what they return.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace stenomap::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

using CommandFactory = Command (*)(CLI::App& parent);

// Every subcommand's --help ends with an example.
inline void set_example(CLI::App* app, const std::string& example) { app->footer("Example:\n  " + example); }

// The --set key=value option shared by commands that run plugins.
inline void add_set_option(CLI::App* app, std::vector<std::string>& assignments) {
  app->add_option("--set", assignments, "Override a plugin parameter, key=value (repeatable); see `stenomap list`")
      ->type_name("KEY=VALUE");
}

}  // namespace stenomap::cli
