// Phantom spec YAML (phantoms/spec.h): parsed into scenes, not rasterised.
#include "framework/util/error.h"
#include "phantoms/spec.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    stenomap::phantoms::parse_spec(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml", 1);
  } catch (const stenomap::Error&) {
  }
  return 0;
}
