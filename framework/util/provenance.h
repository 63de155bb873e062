#pragma once
// What made a result: the resolved config, the code version (git describe at build
// time), library versions, host, date and command line. Every result file carries it.
#include <nlohmann/json.hpp>
#include <string>

namespace stenomap {

const char* code_version();  // generated at build time
nlohmann::json library_versions();
// `config` is the configuration as resolved (defaults filled in).
nlohmann::json provenance(const nlohmann::json& config);
// The command line of this process, set once by the CLI.
void set_command_line(int argc, char** argv);

}  // namespace stenomap
