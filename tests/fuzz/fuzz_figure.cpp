// A figure YAML (framework/render/figure_file.h): the whole file as `stenomap figure`
// reads and checks it before anything renders, then each render panel's keys as
// read_render_panel reads them (its TF preset path resolved against a folder that has none).
#include "framework/render/figure_file.h"
#include "framework/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  stenomap::fuzz::InputFile f(data, size, ".yaml");
  try {
    const stenomap::render::FigureReader r(f.path());
    const stenomap::render::FigureFile file = stenomap::render::read_figure_file(r);
    for (const auto& p : file.panels)
      if (p.kind == "render") r.guard([&] { return stenomap::render::read_render_panel(r, p.node, "/nonexistent", "/nonexistent", file.panel_size); });
  } catch (const stenomap::Error&) {
  }
  return 0;
}
