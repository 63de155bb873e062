// The viewer's saved state (viewer/view_state.h, the figure YAML of render_panel.h) and
// its scripts (viewer/script.h): the first byte picks which.
#include "framework/util/error.h"
#include "tests/fuzz/fuzz_support.h"
#include "viewer/script.h"
#include "viewer/view_state.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  stenomap::fuzz::InputFile f(data + 1, size - 1, ".yaml");
  try {
    if (data[0] & 1) stenomap::viewer::load_script(f.path());
    else stenomap::viewer::load_view_state(f.path());
  } catch (const stenomap::Error&) {
  }
  return 0;
}
