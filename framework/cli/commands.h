#pragma once
// The subcommands of `stenomap`, in the order `stenomap --help` lists them.
#include "framework/cli/command.h"

namespace stenomap::cli {

Command info_command(CLI::App& parent);
Command convert_command(CLI::App& parent);
Command list_command(CLI::App& parent);
Command validate_command(CLI::App& parent);
Command demo_command(CLI::App& parent);

inline const CommandFactory kCommands[] = {
    info_command, convert_command, list_command, validate_command, demo_command,
};

}  // namespace stenomap::cli
