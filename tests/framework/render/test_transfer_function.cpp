#include <catch2/catch.hpp>
#include <filesystem>

#include "framework/render/paraview_preset.h"
#include "framework/util/error.h"
#include "tests/framework/render/render_fixtures.h"
#include "tests/support.h"

using namespace stenomap;
using namespace stenomap::render;

TEST_CASE("a 1-D TF interpolates linearly between its control points and holds the ends") {
  TransferFunction1D tf;
  tf.colors = {{0, 0, 0, 0}, {100, 1, 0.5f, 0}};
  tf.opacity = {{0, 0}, {100, 1}, {200, 0.5f}};
  Rgba mid = tf.evaluate(50);
  CHECK(mid.r == Approx(0.5));
  CHECK(mid.g == Approx(0.25));
  CHECK(mid.a == Approx(0.5));
  CHECK(tf.evaluate(150).a == Approx(0.75));
  CHECK(tf.evaluate(-1000).a == 0);
  CHECK(tf.evaluate(1000).a == Approx(0.5));
  CHECK(tf.evaluate(1000).r == Approx(1));
}

TEST_CASE("the baked table agrees with the exact TF to within a table step") {
  TransferFunction1D tf = test::lumen_tf();
  auto table = TransferFunctionTable::bake(tf, 1024);
  for (float x = -300; x < 700; x += 7.3f) {
    Rgba a = table.lookup(x), b = tf.evaluate(x);
    CHECK(a.a == Approx(b.a).margin(1e-3));
    CHECK(a.r == Approx(b.r).margin(1e-3));
  }
}

TEST_CASE("a TF without opacity points is transparent everywhere") {
  TransferFunction1D tf;
  tf.colors = {{0, 1, 1, 1}};
  CHECK(tf.evaluate(-5).a == 0);
  CHECK(tf.evaluate(5000).a == 0);
}

TEST_CASE("ParaView presets round-trip through JSON") {
  test::TempDir dir;
  TransferFunction1D tf = test::lumen_tf();
  write_paraview_preset(tf, dir / "tf.json");
  TransferFunction1D back = read_paraview_preset(dir / "tf.json");
  CHECK(back.name == "lumen");
  REQUIRE(back.colors.size() == tf.colors.size());
  REQUIRE(back.opacity.size() == tf.opacity.size());
  for (double x : {100.0, 180.0, 333.0, 500.0}) {
    CHECK(back.evaluate(x).a == Approx(tf.evaluate(x).a));
    CHECK(back.evaluate(x).g == Approx(tf.evaluate(x).g));
  }
}

TEST_CASE("a malformed preset is refused with the file and the key named") {
  test::TempDir dir;
  test::write_file(dir / "bad.json", R"([{"Name": "x", "RGBPoints": [0, 1, 1]}])");
  try {
    read_paraview_preset(dir / "bad.json");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("bad.json") && Catch::Contains("RGBPoints"));
  }
  test::write_file(dir / "range.json", R"([{"RGBPoints": [0, 1, 1, 1], "Points": [0, 2.0, 0.5, 0]}])");
  CHECK_THROWS_WITH(read_paraview_preset(dir / "range.json"), Catch::Contains("Points") && Catch::Contains("[0, 1]"));
  test::write_file(dir / "syntax.json", "[{");
  CHECK_THROWS_WITH(read_paraview_preset(dir / "syntax.json"), Catch::Contains("not valid JSON"));
  CHECK_THROWS_WITH(read_paraview_preset(dir / "missing.json"), Catch::Contains("no such file"));
}

TEST_CASE("every shipped preset reads") {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(STENOMAP_SOURCE_DIR "/experiments/tf")) {
    if (e.path().extension() != ".json") continue;
    INFO(e.path());
    CHECK_NOTHROW(read_paraview_preset(e.path().string()));
    ++n;
  }
  CHECK(n >= 2);
}

TEST_CASE("the CCTA coronary preset hides fat and myocardium and shows the contrast-enhanced lumen") {
  TransferFunction1D tf = read_paraview_preset(STENOMAP_SOURCE_DIR "/experiments/tf/ccta_coronary.json");
  CHECK(tf.evaluate(-100).a == 0);  // fat
  CHECK(tf.evaluate(100).a == 0);   // myocardium
  CHECK(tf.evaluate(400).a >= 0.5); // lumen
  Rgba lumen = tf.evaluate(300);
  CHECK(lumen.r > lumen.b);         // red towards white
  Rgba calcium = tf.evaluate(900);
  CHECK(calcium.r > 0.9);
  CHECK(calcium.g > 0.9);
  CHECK(calcium.b > 0.9);
}
