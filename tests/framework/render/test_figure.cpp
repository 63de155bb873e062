#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/render/camera.h"
#include "framework/render/figure.h"
#include "framework/render/paraview_preset.h"
#include "framework/util/error.h"
#include "tests/framework/render/render_fixtures.h"
#include "tests/support.h"

using namespace stenomap;
using namespace stenomap::render;

namespace {

// A data folder with a small tube scene and a TF preset next to the figure file.
struct FigureFixture {
  test::TempDir dir;
  FigureFixture() {
    TubeScene s = three_tube_scene(32);
    std::filesystem::create_directories(dir / "data");
    write_volume(s.intensity, dir / "data/volume.mha");
    write_volume(quantize_unit_interval(s.map), dir / "data/map.mha");
    write_paraview_preset(test::lumen_tf(), dir / "lumen.json");
  }
  std::string figure(const std::string& yaml) {
    test::write_file(dir / "fig.yaml", yaml);
    return dir / "fig.yaml";
  }
  FigureRun run() {
    FigureRun r;
    r.data_dir = dir / "data";
    return r;
  }
};

const char* const two_panels = R"(title: "two panels"
panel_size: [48, 40]
backend: cpu
panels:
  - caption: "(a) conventional"
    volume: volume.mha
    tf: lumen.json
    camera: [0, 20, 1.2]
  - caption: "(b) stenosis"
    volume: volume.mha
    map: map.mha
    tf: lumen.json
    strategy: stenosis
    set: {delta: 0.3, constrict_color: [0, 0, 1]}
  - caption: "(c) slices"
    kind: mpr
    volume: volume.mha
    map: map.mha
)";

}  // namespace

TEST_CASE("a figure puts its panels side by side with captions and a title") {
  FigureFixture f;
  std::string out = render_figure(f.figure(two_panels), f.dir / "out", f.run());
  CHECK(out == f.dir / "out/fig.png");
  Image img = read_png(out);
  // 8-pixel gaps; the MPR of a cube scaled to the panel height: 3 x 40 pixels + 2 x 4 gaps
  CHECK(img.width == 8 + 48 + 8 + 48 + 8 + (3 * 40 + 8) + 8);
  CHECK(img.height == 40 + 40 + 30);  // title, the tallest panel, captions
  CHECK_THAT(test::read_file(out + ".json"), Catch::Contains("provenance") && Catch::Contains("(b) stenosis"));
}

TEST_CASE("composed panels keep their pixels") {
  Image a(10, 12, {1, 0, 0}), b(6, 5, {0, 1, 0});
  Image c = compose_panels({a, b}, {"a", "b"}, "");
  CHECK(c.pixel(8, 0)[0] == 255);
  CHECK(c.pixel(8 + 10 + 8, 0)[1] == 255);
  CHECK(c.height == 12 + 30);
}

TEST_CASE("a figure with an unknown key is refused naming the file, line and key, and writes nothing") {
  FigureFixture f;
  std::string yaml = f.figure("panels:\n  - volume: volume.mha\n    tf: lumen.json\n    camra: [0, 0, 1]\n");
  try {
    render_figure(yaml, f.dir / "out", f.run());
    FAIL("no error");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("fig.yaml:4") && Catch::Contains("camra") && Catch::Contains("camera"));
  }
  CHECK_FALSE(std::filesystem::exists(f.dir / "out/fig.png"));
}

TEST_CASE("a figure is checked whole before the first panel renders") {
  FigureFixture f;
  std::string yaml = f.figure("panels:\n  - volume: volume.mha\n    tf: lumen.json\n  - kind: mpr\n");
  CHECK_THROWS_WITH(render_figure(yaml, f.dir / "out", f.run()), Catch::Contains("fig.yaml:4") && Catch::Contains("panels[1].volume"));
  yaml = f.figure("panels:\n  - volume: volume.mha\n    kind: vr\n");
  CHECK_THROWS_WITH(render_figure(yaml, f.dir / "out", f.run()), Catch::Contains("expected render, mpr or cpr, found 'vr'"));
  // A typed option of a later panel, and a later render panel's preset, are checked
  // before the first panel's volume is read (it does not exist here).
  yaml = f.figure("panels:\n  - volume: missing.mha\n    tf: lumen.json\n  - volume: volume.mha\n    kind: mpr\n    window: wide\n");
  CHECK_THROWS_WITH(render_figure(yaml, f.dir / "out", f.run()), Catch::Contains("fig.yaml:6") && Catch::Contains("window"));
  yaml = f.figure("panels:\n  - volume: missing.mha\n    tf: lumen.json\n  - volume: volume.mha\n    kind: cpr\n    lesions: l.json\n"
                  "    pixel_mm: 9\n");
  CHECK_THROWS_WITH(render_figure(yaml, f.dir / "out", f.run()), Catch::Contains("pixel_mm") && Catch::Contains("0.02 to 5"));
  yaml = f.figure("panels:\n  - volume: missing.mha\n    tf: lumen.json\n  - volume: volume.mha\n    tf: no_preset.json\n");
  CHECK_THROWS_WITH(render_figure(yaml, f.dir / "out", f.run()), Catch::Contains("no_preset.json"));
  yaml = f.figure("panel_size: [.nan, 200]\npanels:\n  - volume: volume.mha\n    tf: lumen.json\n");
  CHECK_THROWS_WITH(render_figure(yaml, f.dir / "out", f.run()), Catch::Contains("panel_size"));
  CHECK_FALSE(std::filesystem::exists(f.dir / "out/fig.png"));
}

TEST_CASE("a figure panel with a missing volume or a bad strategy parameter names it") {
  FigureFixture f;
  CHECK_THROWS_WITH(render_figure(f.figure("panels:\n  - volume: nothing.mha\n    tf: lumen.json\n"), f.dir / "out", f.run()),
                    Catch::Contains("nothing.mha"));
  CHECK_THROWS_WITH(render_figure(f.figure("panels:\n  - volume: volume.mha\n    map: map.mha\n    tf: lumen.json\n"
                                           "    strategy: stenosis\n    set: {delta: 2}\n"),
                                  f.dir / "out", f.run()),
                    Catch::Contains("fig.yaml:5") && Catch::Contains("delta"));
}

TEST_CASE("the shipped figure files are well formed") {
  for (const auto& e : std::filesystem::directory_iterator(STENOMAP_SOURCE_DIR "/experiments/figures")) {
    if (e.path().extension() != ".yaml") continue;
    INFO(e.path());
    // Without their data the first panel's volume is missing; anything else is a defect.
    FigureRun run;
    run.data_dir = "/nonexistent";
    CHECK_THROWS_WITH(render_figure(e.path().string(), "/nonexistent/out", run), Catch::Contains("/nonexistent/"));
  }
}

namespace {
Image crop(const Image& img, int x0, int y0, int w, int h) {
  Image out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) std::copy_n(img.pixel(x0 + x, y0 + y), 3, out.pixel(x, y));
  return out;
}
}  // namespace

// The data contract of experiments/figures: `stenomap phantom` and `stenomap map` make
// the files the figure files name.
TEST_CASE("the shipped three-stenosis figures render end to end from stenomap phantom and stenomap map") {
  test::TempDir dir;
  const std::string data = dir / "data";
  auto r = test::run_cli("--quiet phantom three_stenoses -o '" + data + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  r = test::run_cli("--quiet map '" + data + "/three_stenoses.mha' -o '" + data + "/three_stenoses.map.mha' --u8");
  REQUIRE(r.exit_code == 0);
  for (std::string fig : {"fig3_5_constriction_quantification", "fig3_6_opacity_modulation"}) {
    r = test::run_cli("figure " STENOMAP_SOURCE_DIR "/experiments/figures/" + fig + ".yaml --backend cpu --data '" + data +
                      "' -o '" + (dir / "fig") + "'");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
  }
  // Figure 3.6: 320-pixel panels after 8-pixel gaps under a 40-pixel title.
  Image fig = read_png(dir / "fig/fig3_6_opacity_modulation.png");
  REQUIRE(fig.width == 8 + 4 * (320 + 8));
  Image delta_1 = crop(fig, 8 + 1 * 328, 40, 320, 320), delta_03 = crop(fig, 8 + 3 * 328, 40, 320, 320);
  CHECK(test::non_background_pixels(delta_1, {0, 0, 0}) > 1000);
  ImageDifference d = compare(delta_1, delta_03);
  INFO("delta 1.0 against 0.3: " << d.describe());
  CHECK(d.mean_abs > 1.0 / 255);  // the modulation makes the lumen visibly more transparent
  // The default map marks the stenoses: the stenosis-based panels show the constriction
  // colour (the seed's map showed none there).
  CHECK(test::constriction_coloured_pixels(delta_1) > 50);
  CHECK(test::constriction_coloured_pixels(crop(fig, 8, 40, 320, 320)) == 0);  // (a) conventional: no blue
}

namespace {

// The pixels that the truth voxels of `label` project to (orthographic view, voxel
// centres at (i + 1/2) s in the volume frame), grown by `grow` pixels.
std::vector<uint8_t> footprint(const Volume<uint8_t>& truth, uint8_t label, const Camera& cam, int w, int h, int grow) {
  const RayFrame f = ray_frame(cam, truth.geometry(), w, h);
  std::vector<uint8_t> mask(static_cast<size_t>(w) * h, 0);
  const auto& g = truth.geometry();
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        if (truth(x, y, z) != label) continue;
        const float q[3] = {float((x + 0.5) * g.spacing[0]) - f.eye[0], float((y + 0.5) * g.spacing[1]) - f.eye[1],
                            float((z + 0.5) * g.spacing[2]) - f.eye[2]};
        const float u = (q[0] * f.right[0] + q[1] * f.right[1] + q[2] * f.right[2]) / f.half_height;
        const float v = (q[0] * f.up[0] + q[1] * f.up[1] + q[2] * f.up[2]) / f.half_height;
        const int px = int(std::lround((u / f.aspect + 1) / 2 * w - 0.5)), py = int(std::lround((1 - v) / 2 * h - 0.5));
        for (int dy = -grow; dy <= grow; ++dy)
          for (int dx = -grow; dx <= grow; ++dx)
            if (px + dx >= 0 && py + dy >= 0 && px + dx < w && py + dy < h) mask[size_t(py + dy) * w + px + dx] = 1;
      }
  return mask;
}

bool constriction_coloured(const uint8_t* p) { return p[2] > 40 && p[2] > 2 * std::max(p[0], p[1]); }

}  // namespace

// Issue 14 item 5: the shipped Figures 3.9/3.10-like panels on coronary_tree show
// every significant lesion in the constriction colour, and little else.
TEST_CASE("Figures 3.9/3.10 on coronary_tree: the constriction colour lies on the lesions, each lesion has some",
          "[figure]") {
  test::TempDir dir;
  const std::string data = dir / "data";
  REQUIRE(test::run_cli("--quiet phantom coronary_tree -o '" + data + "'").exit_code == 0);
  REQUIRE(test::run_cli("--quiet map '" + data + "/coronary_tree.mha' -o '" + data + "/coronary_tree.map.mha' --u8")
              .exit_code == 0);
  const auto r = test::run_cli("figure " STENOMAP_SOURCE_DIR "/experiments/figures/fig3_9_3_10_classification.yaml --backend cpu --data '" +
                               data + "' -o '" + (dir / "fig") + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const Image fig = read_png(dir / "fig/fig3_9_3_10_classification.png");
  const int size = 360;
  REQUIRE(fig.width == 8 + 3 * (size + 8));
  const auto truth = read_volume<uint8_t>(data + "/coronary_tree.truth.mha");
  uint8_t labels = 0;  // significant stenoses are labelled 1..n
  for (size_t i = 0; i < truth.voxels(); ++i) labels = std::max(labels, truth[i]);
  REQUIRE(labels == 3);
  const Camera cam = Camera::parse("-20,40,1.2", "camera");  // the figure's camera
  std::vector<std::vector<uint8_t>> feet;
  for (uint8_t l = 1; l <= labels; ++l) feet.push_back(footprint(truth, l, cam, size, size, 2));
  CHECK(test::constriction_coloured_pixels(crop(fig, 8, 40, size, size)) == 0);  // (a) conventional
  for (int panel : {1, 2}) {
    CAPTURE(panel);
    const Image p = crop(fig, 8 + panel * (size + 8), 40, size, size);
    size_t blue = 0, on = 0;
    std::vector<size_t> per(labels, 0);
    for (size_t i = 0; i < size_t(size) * size; ++i) {
      if (!constriction_coloured(p.rgb.data() + 3 * i)) continue;
      ++blue;
      bool any = false;
      for (uint8_t l = 0; l < labels; ++l)
        if (feet[l][i]) any = true, ++per[l];
      on += any;
    }
    INFO("constriction-coloured " << blue << ", on the lesions' footprint " << on);
    REQUIRE(blue > 0);
    CHECK(double(on) / blue >= 0.8);
    for (uint8_t l = 0; l < labels; ++l) {
      INFO("lesion label " << int(l + 1));
      CHECK(per[l] >= 10);
    }
  }
}
