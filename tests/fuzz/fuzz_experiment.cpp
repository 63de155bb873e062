// Experiment YAML (framework/config/experiment.h), with every plugin registered.
#include "framework/config/experiment.h"
#include "framework/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    stenomap::parse_experiment(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const stenomap::Error&) {
  }
  return 0;
}
