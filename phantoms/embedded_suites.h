#pragma once
// The suite specs of phantoms/suites/*.yaml, compiled into the binary (the CMake list
// generates the definition), so a suite works from any working directory.
#include <string>
#include <vector>

namespace stenomap::phantoms {

struct EmbeddedSuite {
  std::string name;  // the file stem: test9, eval10, challenge18
  std::string file;  // phantoms/suites/<name>.yaml, for error messages
  std::string text;
};

const std::vector<EmbeddedSuite>& embedded_suites();

}  // namespace stenomap::phantoms
