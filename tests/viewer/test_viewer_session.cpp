// The viewer's model without a window: state files, edits, selections, and that a saved
// state renders in `stenomap figure` exactly as the session's scene does.
#include <catch2/catch.hpp>

#include <opencv2/imgcodecs.hpp>

#include "framework/render/figure.h"
#include "framework/render/paraview_preset.h"
#include "framework/util/error.h"
#include "tests/viewer/viewer_fixture.h"
#include "viewer/viewer_session.h"

using namespace stenomap;
using namespace stenomap::viewer;

namespace {

ViewState initial_state(const test::ViewerData& d, bool with_map, bool with_features) {
  ViewState s;
  s.panel.volume = d.path("volume.mha");
  if (with_map) s.panel.map = d.path("map.mha");
  if (with_features) s.features = d.path("features.sft");
  s.panel.tf = test::viewer_tf();
  s.panel.strategy = with_map ? "stenosis" : "tf1d";
  s.panel.view.width = 64;
  s.panel.view.height = 48;
  s.backend = "cpu";
  return s;
}

std::string param(const ViewerSession& s, const std::string& key) {
  for (const auto& [k, v] : s.state().panel.set)
    if (k == key) return v;
  return "";
}

using test::crop;
using test::green_pixels;

render::Image render_session(const ViewerSession& s) {
  auto r = render::make_renderer(render::Backend::Cpu);
  r->load(*s.scene());
  return r->render(s.view());
}

}  // namespace

TEST_CASE("a saved state reads back to the same state, and saving it again gives the same file") {
  test::ViewerData d;
  ViewerSession s(initial_state(d, true, true));
  s.set_parameter("delta", "0.3");
  s.view().camera.azimuth_deg = 33.5;
  s.view().camera.elevation_deg = -12.25;
  s.view().camera.look_at = std::array<double, 3>{7.5, 8.25, 9.0};
  s.view().step_voxels = 0.37f;
  s.set_crosshair({5, 6, 7});
  s.set_window_level(600, 150);
  s.set_roi({3, 4, 5, 20, 21, 22});
  s.brush("z", 10.25, 20.5);
  s.invert_axis("map");
  s.move_axis(2, 0);
  s.save(d.path("state.yaml"));

  const ViewState back = load_view_state(d.path("state.yaml"));
  CHECK(back.panel.selection == d.path("state.selection.mha"));
  CHECK(back.panel.volume == d.path("volume.mha"));
  CHECK(back.panel.map == d.path("map.mha"));
  CHECK(back.features == d.path("features.sft"));
  CHECK(back.panel.strategy == "stenosis");
  CHECK(back.panel.view.camera.azimuth_deg == 33.5);
  CHECK(back.panel.view.camera.elevation_deg == -12.25);
  REQUIRE(back.panel.view.camera.look_at);
  CHECK((*back.panel.view.camera.look_at)[1] == 8.25);
  CHECK(back.panel.view.step_voxels == 0.37f);
  CHECK(back.panel.view.width == 64);
  CHECK(back.panel.view.height == 48);
  CHECK(back.crosshair == std::array<int64_t, 3>{5, 6, 7});
  CHECK(back.window == 600);
  CHECK(back.level == 150);
  REQUIRE(back.roi);
  CHECK(*back.roi == std::array<int64_t, 6>{3, 4, 5, 20, 21, 22});
  CHECK(back.brush.at("z") == std::array<double, 2>{10.25, 20.5});
  CHECK(back.selection == SelectionMode::Brush);
  CHECK(back.axes == std::vector<std::string>{"map", "intensity", "z"});
  CHECK(back.inverted == std::vector<std::string>{"map"});
  CHECK(back.panel.tf.opacity.size() == 3);
  CHECK(back.panel.tf.colors[1].g == 0.95f);
  bool delta_saved = false;
  for (const auto& [k, v] : back.panel.set) delta_saved |= k == "delta" && v == "0.3";
  CHECK(delta_saved);

  // Opened again and saved under the same name, the file is the same, byte for byte.
  const std::string first = test::read_file(d.path("state.yaml"));
  ViewerSession again(back);
  CHECK(again.selected_voxels() == s.selected_voxels());
  again.save(d.path("state.yaml"));
  CHECK(test::read_file(d.path("state.yaml")) == first);
}

TEST_CASE("stenomap figure renders a saved state as the session's scene, pixel for pixel") {
  test::ViewerData d;
  auto figure_of = [&](ViewerSession& s, const std::string& name) {
    s.save(d.path(name + ".yaml"));
    render::FigureRun run;
    std::string png = render::render_figure(d.path(name + ".yaml"), d.path("figures"), run);
    return crop(render::read_png(png), 8, 0, s.view().width, s.view().height);
  };
  SECTION("stenosis-based classification with delta and a moved camera") {
    ViewerSession s(initial_state(d, true, false));
    s.set_parameter("delta", "0.3");
    s.set_parameter("constrict_color", "1,0,1");
    s.view().camera.azimuth_deg = 40;
    s.view().camera.elevation_deg = 25;
    s.view().camera.zoom = 1.3;
    render::Image a = render_session(s), b = figure_of(s, "stenosis");
    CHECK(render::compare(a, b).max_abs == 0);
  }
  SECTION("the multidim strategy with a brushed selection, clipped to the ROI cube") {
    ViewerSession s(initial_state(d, false, true));
    s.set_clip_to_roi(true);
    s.set_roi({0, 0, 0, 31, 31, 20});
    s.brush("z", 12, 30);
    s.set_strategy("multidim");
    s.set_parameter("highlight_color", "0,1,0");
    REQUIRE(s.selected_voxels() > 0);
    render::Image a = render_session(s), b = figure_of(s, "multidim");
    CHECK(render::compare(a, b).max_abs == 0);
    // the selection shows: green pixels where the brushed slab is in view
    CHECK(green_pixels(a) > 20);
  }
}

TEST_CASE("the viewer checks parameters against the strategy's declaration") {
  test::ViewerData d;
  ViewerSession s(initial_state(d, true, false));
  const uint64_t version = s.scene_version();
  CHECK_THROWS_WITH(s.set_parameter("delta", "2"), Catch::Contains("delta"));
  CHECK_THROWS_WITH(s.set_parameter("deltaa", "0.5"), Catch::Contains("did you mean 'delta'"));
  CHECK(s.scene_version() == version);
  CHECK(param(s, "delta") == "1");
  s.set_parameter("t_constrict", "0.45");
  CHECK(param(s, "t_constrict") == "0.45");
  CHECK(s.scene_version() > version);
}

TEST_CASE("a state whose strategy cannot be built is refused when it is opened") {
  test::ViewerData d;
  ViewState st = initial_state(d, false, false);
  st.panel.strategy = "stenosis";
  CHECK_THROWS_WITH(ViewerSession(st), Catch::Contains("map"));
}

TEST_CASE("with the crosshair and ROI links on, a saved state reopens to the same file") {
  test::ViewerData d;
  ViewerSession s(initial_state(d, false, false));
  s.set_follow_crosshair(true);
  s.set_clip_to_roi(true);
  s.set_roi({4, 5, 6, 20, 21, 22});
  s.set_crosshair({10, 11, 12});
  s.save(d.path("linked.yaml"));
  ViewerSession again(load_view_state(d.path("linked.yaml")));
  CHECK(again.view().camera.look_at == s.view().camera.look_at);
  again.save(d.path("linked.yaml"));
  const std::string first = test::read_file(d.path("linked.yaml"));
  ViewerSession third(load_view_state(d.path("linked.yaml")));
  third.save(d.path("linked.yaml"));
  CHECK(test::read_file(d.path("linked.yaml")) == first);
  CHECK(third.state().follow_crosshair);
  CHECK(third.view().clip.lo[1] == Approx(5.0 / 32));
}

TEST_CASE("a strategy that cannot be built is refused and the current one kept") {
  test::ViewerData d;
  ViewerSession s(initial_state(d, false, false));
  CHECK_THROWS_WITH(s.set_strategy("stenosis"), Catch::Contains("map"));
  CHECK(s.state().panel.strategy == "tf1d");
  CHECK_THROWS(s.set_strategy("no_such_strategy"));
  // switching back restores the parameters set before
  ViewerSession m(initial_state(d, true, false));
  m.set_parameter("delta", "0.2");
  m.set_strategy("tf1d");
  m.set_strategy("stenosis");
  CHECK(param(m, "delta") == "0.2");
}

TEST_CASE("brushing selects exactly the rows inside every brushed range") {
  test::ViewerData d;
  ViewerSession s(initial_state(d, false, true));
  const auto& t = *s.features();
  s.brush("z", 8, 15.5);
  s.brush("intensity", 300, 1000);
  size_t expected = 0;
  for (size_t r = 0; r < t.rows(); ++r) {
    bool in = t.at(r, 1) >= 8 && t.at(r, 1) <= 15.5 && t.at(r, 0) >= 300;
    expected += in;
    CHECK(bool(s.selected_rows()[r]) == in);
    CHECK(bool(s.selection()[t.voxels[r]]) == in);
  }
  REQUIRE(expected > 0);
  CHECK(s.selected_voxels() == expected);
  s.clear_brush("intensity");
  CHECK(s.selected_voxels() > expected);
  s.clear_selection();
  CHECK(s.selected_voxels() == 0);
}

TEST_CASE("the ROI cube selects the table's rows inside it, or its own voxels without a table") {
  test::ViewerData d;
  ViewerSession without(initial_state(d, false, false));
  without.set_roi({30, 2, 5, 40, 3, 5});  // clamped to x <= 31
  CHECK(*without.state().roi == std::array<int64_t, 6>{30, 2, 5, 31, 3, 5});
  CHECK(without.selected_voxels() == 2 * 2 * 1);

  ViewerSession with(initial_state(d, false, true));
  with.set_roi({0, 0, 10, 31, 31, 12});
  size_t expected = 0;
  for (size_t r = 0; r < with.features()->rows(); ++r) {
    int64_t z = int64_t(with.features()->voxels[r] / (32 * 32));
    expected += z >= 10 && z <= 12;
  }
  CHECK(with.selected_voxels() == expected);
  CHECK(with.state().selection == SelectionMode::Roi);
}

TEST_CASE("k-means selections are the same for the same seed, and follow the chosen cluster") {
  test::ViewerData d;
  ViewerSession a(initial_state(d, false, true)), b(initial_state(d, false, true));
  a.run_kmeans(3);
  b.run_kmeans(3);
  CHECK(a.selected_rows() == b.selected_rows());
  REQUIRE(a.clusters());
  CHECK(a.selected_voxels() == a.clusters()->sizes[0]);
  a.select_cluster(2);
  CHECK(a.selected_voxels() == a.clusters()->sizes[2]);
  CHECK(a.clusters()->sizes[0] >= a.clusters()->sizes[2]);
  CHECK_THROWS_WITH(a.run_kmeans(1), Catch::Contains("k"));
}

TEST_CASE("the crosshair link writes the orbit centre and the ROI link the clip box into the panel") {
  test::ViewerData d;
  ViewerSession s(initial_state(d, false, false));
  s.set_follow_crosshair(true);
  s.set_crosshair({3, 4, 5});
  REQUIRE(s.view().camera.look_at);
  CHECK((*s.view().camera.look_at)[0] == Approx(3.5 * 0.5));
  CHECK((*s.view().camera.look_at)[2] == Approx(5.5 * 0.5));
  s.set_clip_to_roi(true);
  s.set_roi({8, 0, 16, 23, 31, 31});
  CHECK(s.view().clip.lo[0] == Approx(8.0 / 32));
  CHECK(s.view().clip.hi[0] == Approx(24.0 / 32));
  CHECK(s.view().clip.lo[2] == Approx(0.5));
  s.set_clip_to_roi(false);
  CHECK(s.view().clip.hi[0] == 1.0f);
}

TEST_CASE("bad state files are refused with the file, the line and the key") {
  test::ViewerData d;
  ViewerSession s(initial_state(d, true, false));
  s.save(d.path("good.yaml"));
  std::string text = test::read_file(d.path("good.yaml"));
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    test::write_file(d.path("bad.yaml"), t);
    return d.path("bad.yaml");
  };
  CHECK_THROWS_WITH(load_view_state(with("crosshair:", "crosshairs:")), Catch::Contains("bad.yaml:") && Catch::Contains("did you mean 'crosshair'"));
  CHECK_THROWS_WITH(load_view_state(with("selection: none", "selection: lasso")), Catch::Contains("expected none, roi, brush or kmeans"));
  CHECK_THROWS_WITH(load_view_state(with("window: 800", "window: -5")), Catch::Contains("window"));
  CHECK_THROWS_WITH(load_view_state(d.path("missing.yaml")), Catch::Contains("no such state file"));
  // a brush needs a feature table
  CHECK_THROWS_WITH(ViewerSession(load_view_state(with("selection: none", "selection: brush"))), Catch::Contains("--features"));
}
