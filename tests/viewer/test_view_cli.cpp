// `stenomap view` in a real window under Xvfb: scripted input, screenshots against the
// headless render of the saved state, state round trips, and the no-display error.
#include <catch2/catch.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "framework/render/image.h"
#include "tests/viewer/viewer_fixture.h"
#include "viewer/view_state.h"

using namespace stenomap;

namespace {

std::string with_xvfb() { return std::string(STENOMAP_SOURCE_DIR) + "/tests/viewer/with_xvfb.sh " + STENOMAP_BIN; }

using test::crop;
using test::green_pixels;

// The 3D pane of a screenshot, from the rectangle in its .json.
render::Image view_pane(const std::string& png) {
  auto panes = nlohmann::json::parse(test::read_file(png + ".json"))["panes"]["3d"];
  return crop(render::read_png(png), panes[0], panes[1], panes[2], panes[3]);
}

// The one panel of `stenomap figure <state>` (no title: at x = 8, y = 0).
render::Image figure_panel(const test::ViewerData& d, const std::string& state) {
  auto r = test::run_cli("figure " + d.path(state) + " -o " + d.path("figures"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  viewer::ViewState s = viewer::load_view_state(d.path(state));
  std::string stem = state.substr(0, state.rfind('.'));
  return crop(render::read_png(d.path("figures/" + stem + ".png")), 8, 0, s.panel.view.width, s.panel.view.height);
}

// The renderer's own tolerance between backends (test_ray_casters.cpp).
void require_same_image(const render::Image& a, const render::Image& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  render::ImageDifference d = render::compare(a, b, 8);
  INFO(d.describe());
  CHECK(d.mean_abs <= 2.0 / 255);
  CHECK(d.share_above <= 0.01);
}

}  // namespace

TEST_CASE("without a display, stenomap view fails with one line saying so") {
  test::ViewerData d;
  auto r = test::run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(STENOMAP_BIN) + " view " + d.path("volume.mha"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("no display"));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
}

TEST_CASE("a scripted session's screenshots equal the headless renders of its saved states, which round-trip") {
  test::ViewerData d;
  test::write_file(d.path("actions.yaml"), R"(actions:
  - set: {delta: 0.3}
  - drag: {pane: 3d, from: [0.5, 0.5], to: [0.6, 0.45]}
  - roi: {pane: axial, from: [4, 6], to: [20, 24]}
  - brush: {axis: z, from: 8, to: 20}
  - save_state: a.yaml
  - screenshot: a.png
  - set: {strategy: multidim, highlight_color: [0, 1, 0]}
  - save_state: b.yaml
)");
  const std::string common = " --tf " + d.path("lumen.json") + " --size 160x160";
  auto r = test::run_command("cd " + d.dir.path.string() + " && " + with_xvfb() + " view volume.mha --map map.mha --features features.sft" +
                             common + " --script actions.yaml --screenshot b.png");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);

  // The input went through the panes' handlers.
  viewer::ViewState a = viewer::load_view_state(d.path("a.yaml"));
  bool delta = false;
  for (const auto& [k, v] : a.panel.set) delta |= k == "delta" && v == "0.3";
  CHECK(delta);
  CHECK(a.panel.strategy == "stenosis");
  CHECK(a.panel.view.camera.azimuth_deg == Approx(-8).margin(1e-9));   // 16 pixels right, 0.5 degree each
  CHECK(a.panel.view.camera.elevation_deg == Approx(-4).margin(1e-9)); // 8 pixels up
  REQUIRE(a.roi);
  CHECK((*a.roi)[0] == 4);
  CHECK((*a.roi)[3] == 20);
  CHECK((*a.roi)[1] == 6);
  CHECK((*a.roi)[4] == 24);
  CHECK((*a.roi)[2] == 16 - 9);  // a new cube is as deep as its face is wide (18), about the slice z = 16
  CHECK((*a.roi)[5] == 16 + 9);
  REQUIRE(a.brush.count("z"));
  // within half a pixel of the 130-pixel axis over z in [0, 31] (the pointer is in whole pixels)
  CHECK(a.brush["z"][0] == Approx(8).margin(0.5 * 31 / 130));
  CHECK(a.brush["z"][1] == Approx(20).margin(0.5 * 31 / 130));
  CHECK(a.selection == viewer::SelectionMode::Brush);

  // While the 3D view was dragged it showed previews at 1/4 of the resolution.
  auto frames = nlohmann::json::parse(test::read_file(d.path("b.png.json")))["frames"];
  CHECK(frames["preview"].get<int>() >= 1);
  CHECK(frames["full"].get<int>() >= 2);

  // The 3D pane is the headless render of the saved state.
  require_same_image(view_pane(d.path("a.png")), figure_panel(d, "a.yaml"));
  render::Image b_pane = view_pane(d.path("b.png"));
  require_same_image(b_pane, figure_panel(d, "b.yaml"));
  CHECK(green_pixels(b_pane) > 50);  // the brushed voxels in the highlight colour

  // Reopened, the state shows the same view and saves the same file.
  test::write_file(d.path("save.yaml"), "actions:\n  - save_state: c.yaml\n");
  r = test::run_command("cd " + d.dir.path.string() + " && " + with_xvfb() + " view --state b.yaml --script save.yaml --screenshot c.png");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  require_same_image(view_pane(d.path("c.png")), b_pane);
  std::string b_text = test::read_file(d.path("b.yaml")), c_text = test::read_file(d.path("c.yaml"));
  const std::string c_sel = "c.selection.mha", b_sel = "b.selection.mha";
  c_text.replace(c_text.find(c_sel), c_sel.size(), b_sel);
  CHECK(c_text == b_text);
}

TEST_CASE("parallel-coordinates axes move and invert with the mouse, and k-means runs from the pane's controls") {
  test::ViewerData d;
  // The pane is 386 pixels wide (160 + 6 + 220); three axes at x = 70, 193 and 316, their
  // labels 40 pixels above the bottom of the 250-pixel pane.
  test::write_file(d.path("axes.yaml"), R"(actions:
  - drag: {pane: pcp, from: [0.18135, 0.84], to: [0.81865, 0.84]}
  - invert: map
  - kmeans: {k: 3, cluster: 1}
  - tf_point: {index: 1, to: [260, 0.6]}
  - save_state: s.yaml
)");
  auto r = test::run_command("cd " + d.dir.path.string() + " && " + with_xvfb() +
                             " view volume.mha --features features.sft --tf lumen.json --size 160x160 --script axes.yaml");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  viewer::ViewState s = viewer::load_view_state(d.path("s.yaml"));
  CHECK(s.axes == std::vector<std::string>{"z", "map", "intensity"});
  CHECK(s.inverted == std::vector<std::string>{"map"});
  CHECK(s.selection == viewer::SelectionMode::KMeans);
  CHECK(s.k == 3);
  CHECK(s.cluster == 1);
  CHECK(s.panel.strategy == "multidim");  // the default with a feature table and no map
  // The TF editor's point 1 (250 HU, 0.3) was dragged: the canvas is 320 pixels over the
  // histogram range (about 500 HU here) and 110 pixels over alpha in [0,1].
  REQUIRE(s.panel.tf.opacity.size() == 3);
  CHECK(s.panel.tf.opacity[1].x == Approx(260).margin(1.0));
  CHECK(s.panel.tf.opacity[1].alpha == Approx(0.6).margin(0.5 / 110 + 1e-6));
  CHECK(s.panel.tf.opacity[2].x == 400);
}

TEST_CASE("clicks and drags land on the voxels the slice panes draw there") {
  // Found in the screenshot, not computed with the panes' own mapping: a tube's bright
  // disc in the axial pane, and the ROI cube's orange right edge.
  test::ViewerData d;
  test::write_file(d.path("one.yaml"), R"(actions:
  - crosshair: {pane: coronal, at: [16, 4]}
  - roi: {pane: axial, from: [2, 2], to: [5, 29]}
  - save_state: one.yaml
)");
  const std::string run = "cd " + d.dir.path.string() + " && " + with_xvfb();
  auto r = test::run_command(run + " view volume.mha --size 256x256 --script one.yaml --screenshot one.png");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  auto pane = nlohmann::json::parse(test::read_file(d.path("one.png.json")))["panes"]["axial"];
  const int px = pane[0], py = pane[1], pw = pane[2], ph = pane[3];
  render::Image axial = crop(render::read_png(d.path("one.png")), px, py, pw, ph);
  // the right tube (x = 24 voxels): bright grey pixels in the right third
  double sx = 0, sy = 0, n = 0;
  int edge = -1, left_edge = 1 << 20;
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      const uint8_t* c = axial.pixel(x, y);
      if (x > pw * 0.6 && c[0] > 150 && std::abs(c[0] - c[2]) < 10) sx += x, sy += y, n += 1;
      if (c[0] > 200 && c[1] > 150 && c[1] < 230 && c[2] < 80) edge = std::max(edge, x), left_edge = std::min(left_edge, x);
    }
  REQUIRE(n > 10);
  REQUIRE(edge > 0);
  const double cx = sx / n, cy = sy / n;
  test::write_file(d.path("two.yaml"), fmt::format(R"(actions:
  - click: {{pane: axial, at: [{}, {}]}}
  - drag: {{pane: axial, from: [{}, 0.5], to: [{}, 0.5]}}
  - save_state: two.yaml
  - drag: {{pane: axial, from: [{}, 0.5], to: [0.95, 0.5]}}
  - save_state: three.yaml
)", cx / pw, cy / ph, edge / double(pw), (edge + 13) / double(pw), left_edge / double(pw)));
  r = test::run_command(run + " view --state one.yaml --script two.yaml");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  viewer::ViewState two = viewer::load_view_state(d.path("two.yaml"));
  const auto& at = two.crosshair;
  CHECK(std::abs(at[0] - 24) <= 1);
  CHECK(std::abs(at[1] - 16) <= 1);
  CHECK(at[2] == 4);
  CHECK(d.scene.intensity(at[0], at[1], at[2]) > 150);  // inside the lumen
  REQUIRE(two.roi);
  CHECK((*two.roi)[0] == 2);                                    // the left edge stays
  CHECK((*two.roi)[3] >= 8);                                    // 13 pixels at 2.5 pixels a voxel to the right
  CHECK((*two.roi)[3] <= 11);
  CHECK((*two.roi)[1] == 2);
  CHECK((*two.roi)[4] == 29);
  // the left edge dragged past the right one stops there
  viewer::ViewState three = viewer::load_view_state(d.path("three.yaml"));
  REQUIRE(three.roi);
  CHECK((*three.roi)[0] == (*two.roi)[3]);
  CHECK((*three.roi)[3] == (*two.roi)[3]);
}

TEST_CASE("a ParaView preset loaded in the viewer is the TF of the saved state") {
  test::ViewerData d;
  render::TransferFunction1D other = test::viewer_tf();
  other.name = "other";
  other.opacity = {{100, 0.0f}, {300, 0.5f}};
  render::write_paraview_preset(other, d.path("other.json"));
  test::write_file(d.path("load.yaml"), "actions:\n  - set: {tf: other.json}\n  - save_state: s.yaml\n");
  auto r = test::run_command("cd " + d.dir.path.string() + " && " + with_xvfb() +
                             " view volume.mha --tf lumen.json --size 96x96 --script load.yaml");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  viewer::ViewState s = viewer::load_view_state(d.path("s.yaml"));
  CHECK(s.panel.tf.name == "other");
  REQUIRE(s.panel.tf.opacity.size() == 2);
  CHECK(s.panel.tf.opacity[1].x == 300);
  CHECK(s.panel.tf.opacity[1].alpha == 0.5f);
}

TEST_CASE("script errors stop the viewer with the script's file and line") {
  test::ViewerData d;
  test::write_file(d.path("bad.yaml"), "actions:\n  - wait: 1\n  - brush: {axis: nope, from: 0, to: 1}\n");
  auto r = test::run_command("cd " + d.dir.path.string() + " && " + with_xvfb() +
                             " view volume.mha --features features.sft --size 96x96 --script bad.yaml");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("bad.yaml:3") && Catch::Contains("no axis 'nope'"));
}

TEST_CASE("a click on a lesion row puts the crosshair on the lesion and faces the 3D camera to it") {
  test::ViewerData d;
  const Geometry& g = d.scene.intensity.geometry();
  const auto a = g.to_physical({8, 20, 12}), b = g.to_physical({24, 10, 20.4});
  nlohmann::json lesion_a{{"id", 1}, {"branch", 0}, {"centre_mm", a}, {"degree_percent", 72.0}, {"length_mm", 5.0},
                          {"mld_mm", 0.9}, {"plaque", "noncalcified"}, {"significant", true}};
  nlohmann::json lesion_b{{"id", 2}, {"branch", 1}, {"centre_mm", b}, {"degree_percent", 38.0}, {"length_mm", 3.5},
                          {"mld_mm", 1.8}, {"plaque", "mixed"}, {"significant", false}};
  test::write_file(d.path("lesions.json"), nlohmann::json{{"lesions", {lesion_a, lesion_b}}}.dump());
  {
    // Branch 1: the middle tube's axis (x = y = extent / 2), along z.
    std::string csv = "branch,parent,point,x,y,z,arc_mm,radius_mm,diameter_mm,reference_mm,degree\n";
    const int64_t n = g.size[2];
    for (int64_t k = 0; k < n; ++k) {
      const auto p = g.to_physical({0.5 * double(g.size[0]) - 0.5, 0.5 * double(g.size[1]) - 0.5, double(k)});
      csv += fmt::format("1,-1,{},{},{},{},{},1,2,2,0\n", k, p[0], p[1], p[2], double(k) * g.spacing[2]);
    }
    test::write_file(d.path("lesions.centrelines.csv"), csv);
  }
  test::write_file(d.path("map.mha.json"), R"({"T_constrict": 0.45})");  // as `stenomap map` writes it
  test::write_file(d.path("pick.yaml"), R"(actions:
  - lesion: 2
  - save_state: picked.yaml
  - screenshot: picked.png
)");
  auto r = test::run_command("cd " + d.dir.path.string() + " && " + with_xvfb() +
                             " view volume.mha --map map.mha --lesions lesions.json --script pick.yaml");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const viewer::ViewState s = viewer::load_view_state(d.path("picked.yaml"));
  CHECK(s.lesions == d.path("lesions.json"));
  // The bottom pane (no feature table) shows the lesion's CPR and cross-section: most of
  // it is image, not the pane's empty background.
  {
    auto pane = nlohmann::json::parse(test::read_file(d.path("picked.png.json")))["panes"]["pcp"];
    const render::Image reading = crop(render::read_png(d.path("picked.png")), pane[0], pane[1], pane[2], pane[3]);
    size_t lit = 0;
    for (int y = 0; y < reading.height; ++y)
      for (int x = 0; x < reading.width; ++x) lit += reading.pixel(x, y)[0] > 40 || reading.pixel(x, y)[1] > 40;
    CHECK(double(lit) / double(reading.width * reading.height) > 0.2);
    // The centrelines over the 3D view (on by default with lesions): cyan, and the
    // selected lesion's stretch orange.
    const render::Image view = view_pane(d.path("picked.png"));
    size_t cyan = 0;
    for (int y = 0; y < view.height; ++y)
      for (int x = 0; x < view.width; ++x) {
        const uint8_t* c = view.pixel(x, y);
        cyan += c[0] < 90 && c[1] > 170 && c[2] > 170;
      }
    CHECK(cyan > 20);
  }
  // The map's detection level, from its sidecar.
  CHECK(std::count(s.panel.set.begin(), s.panel.set.end(), std::pair<std::string, std::string>{"t_constrict", "0.45"}) == 1);
  // The crosshair within 1 mm of the lesion's centre.
  std::array<double, 3> at{double(s.crosshair[0]), double(s.crosshair[1]), double(s.crosshair[2])};
  const auto p = g.to_physical(at);
  CHECK(std::hypot(p[0] - b[0], p[1] - b[1], p[2] - b[2]) <= 1.0);
  // The camera looks at the lesion from beyond it: its forward is minus the direction from
  // the volume's centre to the lesion (camera.cpp: (-sin az cos el, cos az cos el, -sin el)).
  const auto mid = g.to_physical({0.5 * double(g.size[0] - 1), 0.5 * double(g.size[1] - 1), 0.5 * double(g.size[2] - 1)});
  std::array<double, 3> dir{b[0] - mid[0], b[1] - mid[1], b[2] - mid[2]};
  const double n = std::hypot(dir[0], dir[1], dir[2]);
  const double az = s.panel.view.camera.azimuth_deg * M_PI / 180, el = s.panel.view.camera.elevation_deg * M_PI / 180;
  const std::array<double, 3> forward{-std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), -std::sin(el)};
  CHECK(forward[0] * dir[0] / n + forward[1] * dir[1] / n + forward[2] * dir[2] / n == Approx(-1).margin(1e-6));
  REQUIRE(s.panel.view.camera.look_at.has_value());
  for (int k = 0; k < 3; ++k) CHECK((*s.panel.view.camera.look_at)[k] == Approx((g.to_index(b)[k] + 0.5) * g.spacing[k]).margin(1e-6));
  // A row that is not there is the script's error, naming its line.
  test::write_file(d.path("bad.yaml"), "actions:\n  - wait: 1\n  - lesion: 3\n");
  auto bad = test::run_command("cd " + d.dir.path.string() + " && " + with_xvfb() +
                               " view volume.mha --lesions lesions.json --script bad.yaml");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.output, Catch::Contains("bad.yaml:3") && Catch::Contains("the lesion table shows 2 rows"));
}
