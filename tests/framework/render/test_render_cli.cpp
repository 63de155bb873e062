#include <catch2/catch.hpp>
#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/render/image.h"
#include "framework/render/paraview_preset.h"
#include "tests/framework/render/render_fixtures.h"
#include "tests/support.h"

using namespace stenomap;
using namespace stenomap::render;
namespace fs = std::filesystem;

namespace {
struct CliData {
  test::TempDir dir;
  CliData() {
    TubeScene s = three_tube_scene(32);
    write_volume(s.intensity, dir / "ct.mha");
    write_volume(quantize_unit_interval(s.map), dir / "map.mha");
    write_paraview_preset(test::lumen_tf(), dir / "tf.json");
  }
  std::string q(const std::string& name) const { return "'" + (dir / name) + "'"; }
};
}  // namespace

TEST_CASE("stenomap render writes a PNG of the requested size on both backends") {
  CliData d;
  for (std::string backend : {"cpu", "gl"}) {
    INFO(backend);
    auto r = test::run_cli("render " + d.q("ct.mha") + " --map " + d.q("map.mha") + " --tf " + d.q("tf.json") +
                           " --strategy stenosis --delta 0.3 --size 64x48 --backend " + backend + " -o " + d.q(backend + ".png"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    Image img = read_png(d.dir / (backend + ".png"));
    CHECK(img.width == 64);
    CHECK(img.height == 48);
    CHECK(test::non_background_pixels(img, {0, 0, 0}) > 100);
  }
}

TEST_CASE("stenomap render refuses bad input with one error line and no output") {
  CliData d;
  test::write_file(d.dir / "bad.json", "[{\"RGBPoints\": [0, 1]}]");
  auto r = test::run_cli("render " + d.q("ct.mha") + " --tf " + d.q("bad.json") + " -o " + d.q("out.png"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::StartsWith("stenomap: error: ") && Catch::Contains("bad.json") && Catch::Contains("RGBPoints"));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(d.dir / "out.png"));

  r = test::run_cli("render " + d.q("ct.mha") + " --tf " + d.q("tf.json") + " --strategy stenosis -o " + d.q("out.png"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("stenosis map"));

  r = test::run_cli("render " + d.q("ct.mha") + " --tf " + d.q("tf.json") + " --size 64 -o " + d.q("out.png"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("--size"));

  r = test::run_cli("render " + d.q("ct.mha") + " --tf " + d.q("tf.json") + " --clip 0,0,0,1,1 -o " + d.q("out.png"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("--clip") && Catch::Contains("x0,y0,z0,x1,y1,z1"));

  r = test::run_cli("render " + d.q("ct.mha") + " --tf " + d.q("tf.json") + " --strategy stenosus -o " + d.q("out.png"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("stenosis"));
  CHECK_FALSE(fs::exists(d.dir / "out.png"));
}

TEST_CASE("stenomap mpr writes three slices and names a bad --roi") {
  CliData d;
  auto r = test::run_cli("mpr " + d.q("ct.mha") + " --map " + d.q("map.mha") + " --at 16,16,16 --roi 4,12,10,12,20,22 -o " + d.q("mpr.png"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  // The reading layout: three cubic panes of the default 400-pixel height.
  const auto png = read_png(d.dir / "mpr.png");
  CHECK(png.height == 400);
  CHECK(png.width == 3 * 400 + 8);
  // --pixel keeps one physical scale for all three.
  r = test::run_cli("mpr " + d.q("ct.mha") + " --pixel 0.5 -o " + d.q("mpr1.png"));  // the spacing
  REQUIRE(r.exit_code == 0);
  CHECK(read_png(d.dir / "mpr1.png").width == 3 * 32 + 8);
  r = test::run_cli("mpr " + d.q("ct.mha") + " --roi 1,2,3 -o " + d.q("x.png"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("--roi"));
}

TEST_CASE("stenomap bench render times both backends") {
  auto r = test::run_cli("bench render --n 24 --frames 1 --width 32 --height 32");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("gl ") && Catch::Contains("cpu ") && Catch::Contains("ms/frame"));
}

TEST_CASE("without an EGL driver the GL backend fails with one clear line and no output") {
  CliData d;
  // GLVND finds no vendor library: no EGL at all.
  setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json", 1);
  auto r = test::run_cli("render " + d.q("ct.mha") + " --tf " + d.q("tf.json") + " --backend gl -o " + d.q("gl.png"));
  unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::StartsWith("stenomap: error: OpenGL (EGL, headless): "));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(d.dir / "gl.png"));
}

TEST_CASE("the render commands' help ends with an example") {
  for (std::string cmd : {"render", "mpr", "figure", "bench render"}) {
    auto r = test::run_cli(cmd + " --help");
    INFO(cmd);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("Example:\n  stenomap " + cmd.substr(0, cmd.find(' '))));
  }
}

TEST_CASE("stenomap render's default camera is an anterior view with the volume filling the frame", "[camera]") {
  test::TempDir dir;
  Geometry g;  // the shape of a flat abdominal crop that covered 5 % of the image before
  g.size = {157, 393, 34};
  g.spacing = {0.8, 0.8, 2.5};
  write_volume(Volume<float>(g, 400.f), dir / "flat.mha");
  write_paraview_preset(test::lumen_tf(), dir / "tf.json");
  auto coverage = [&](const std::string& extra) {
    const auto r = test::run_cli("render " + (dir / "flat.mha") + " --tf " + (dir / "tf.json") + " --backend cpu --size 128x128 " +
                                 extra + " -o " + (dir / "r.png"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const Image img = read_png(dir / "r.png");
    return double(test::non_background_pixels(img, {0, 0, 0})) / (img.width * img.height);
  };
  // Anterior: x (125.6 mm) across, z (85 mm) up: the width fills the frame.
  const double filled = coverage("");
  CHECK(filled > 0.6);
  CHECK(filled < 0.75);
  CHECK(coverage("--camera 0,0,1") < 0.15);  // zoom 1: the bounding sphere fits
}
