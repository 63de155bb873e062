// ParaView transfer-function preset JSON (framework/render/paraview_preset.h).
#include "framework/render/paraview_preset.h"
#include "framework/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  stenomap::fuzz::InputFile f(data, size, ".json");
  try {
    stenomap::render::read_paraview_preset(f.path());
  } catch (const stenomap::Error&) {
  }
  return 0;
}
