// stenomap: the command-line entry point. Parses the global options, dispatches to one
// subcommand, and turns every user error into one line on stderr and an exit code
// (2: usage or config, 1: runtime).
#include <fmt/format.h>
#include <oneapi/tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <thread>

#include "app/command.h"
#include "framework/registry/parameter.h"
#include "framework/util/error.h"
#include "framework/util/memory_budget.h"
#include "framework/util/progress.h"
#include "framework/util/provenance.h"

int main(int argc, char** argv) {
  using namespace stenomap;
  stenomap::set_command_line(argc, argv);
  CLI::App app{"stenomap: stenosis maps, transfer functions and their evaluation for direct volume rendering"};
  app.footer("Run `stenomap <command> --help` for a command's options and an example.");
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  int threads = 0;
  bool quiet = false;
  app.add_option("--threads", threads, "Worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet", quiet, "No progress output");
  std::string max_memory;
  app.add_option("--max-memory", max_memory,
                 "Memory the preflight plans with, e.g. 16G or 512M (default: what the machine and its limits leave "
                 "free; 0: no check). A command whose estimated need exceeds it is refused before reading");

  std::vector<cli::Command> commands;
  auto table = cli::command_table();
  std::stable_sort(table.begin(), table.end(), [](auto& a, auto& b) { return a.order < b.order; });
  for (const auto& entry : table) commands.push_back(entry.factory(app));

  // Each word that is not an option names a command (and a command group its
  // subcommand): an unknown one is said as such, with the nearest name, not as a
  // missing subcommand.
  const CLI::App* level = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (level == &app && (word == "--threads" || word == "--max-memory")) {
      ++i;
      continue;
    }
    if (!word.empty() && word[0] == '-') continue;
    const auto subs = level->get_subcommands({});
    if (subs.empty()) break;  // a command's own arguments
    const CLI::App* next = nullptr;
    std::vector<std::string> names;
    for (const CLI::App* sub : subs) {
      names.push_back(sub->get_name());
      if (sub->get_name() == word) next = sub;
    }
    if (!next) {
      const std::string hint = closest_name(word, names);
      const std::string group = level == &app ? "" : level->get_name() + " ";
      fmt::print(stderr, "stenomap: error: command line: unknown {}command '{}'{}; `stenomap {}--help` lists them\n", group,
                 word, hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint), group);
      return 2;
    }
    level = next;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    fmt::print(stderr, "stenomap: error: command line: {}\n", e.what());
    return 2;
  }

  Progress::set_quiet(quiet);
  if (!max_memory.empty()) {
    try {
      set_memory_budget(parse_memory_size(max_memory));
    } catch (const Error& e) {
      fmt::print(stderr, "stenomap: error: {}: {}\n", e.subject(), e.reason());
      return e.exit_code();
    }
  }
  unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads > 0 ? static_cast<size_t>(threads) : hw);
  try {
    for (auto& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const Error& e) {
    fmt::print(stderr, "stenomap: error: {}: {}\n", e.subject(), e.reason());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "stenomap: error: memory: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "stenomap: error: internal: {}\n", e.what());
    return 1;
  }
  return 2;
}
