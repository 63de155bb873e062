// Image regression against small reference PNGs in tests/framework/render/golden/.
// They are regenerated only on purpose, after a deliberate change of the rendering:
//   STENOMAP_UPDATE_GOLDEN=1 build/bin/test_tf "[golden]"
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "framework/render/paraview_preset.h"
#include "tests/framework/render/render_fixtures.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

struct Tolerance {
  double share;  // of pixels differing by more than 8/255
  int max_abs;   // largest channel difference
};

void check_golden(const std::string& name, const Image& img, Tolerance tol) {
  const std::string path = STENOMAP_SOURCE_DIR "/tests/framework/render/golden/" + name + ".png";
  if (std::getenv("STENOMAP_UPDATE_GOLDEN")) {
    write_png(img, path);
    WARN("rewrote " << path);
    return;
  }
  REQUIRE(std::filesystem::exists(path));
  ImageDifference d = compare(img, read_png(path), 8);
  INFO(name << ": " << d.describe());
  CHECK(d.share_above <= tol.share);
  CHECK(d.max_abs <= tol.max_abs);
}

RenderScene ccta_scene(const std::string& strategy, std::vector<std::string> set) {
  ClassificationInputs in;
  in.stenosis_map = tubes64().map;
  return {tubes64().intensity, read_paraview_preset(STENOMAP_SOURCE_DIR "/experiments/tf/ccta_coronary.json"),
          make_strategy(strategy, set, in)};
}

}  // namespace

// The CPU reference is deterministic: only rounding may move a pixel.
TEST_CASE("the CPU rendering of the tube scene matches its reference images", "[golden]") {
  check_golden("tubes_tf1d", render_with(Backend::Cpu, ccta_scene("tf1d", {}), small_view()), {0.002, 24});
  check_golden("tubes_stenosis_delta03", render_with(Backend::Cpu, ccta_scene("stenosis", {"delta=0.3"}), small_view()),
               {0.002, 24});
}

// The GL backend against the same references, with the GL-against-CPU allowance.
TEST_CASE("the GL rendering of the tube scene matches the reference images", "[golden]") {
  if (std::getenv("STENOMAP_UPDATE_GOLDEN")) return;
  check_golden("tubes_tf1d", render_with(Backend::Gl, ccta_scene("tf1d", {}), small_view()), {0.01, 128});
  check_golden("tubes_stenosis_delta03", render_with(Backend::Gl, ccta_scene("stenosis", {"delta=0.3"}), small_view()),
               {0.01, 128});
}
