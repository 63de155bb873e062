// Scripts of `stenomap view --script`: what they parse to, and their errors.
#include <catch2/catch.hpp>

#include "framework/util/error.h"
#include "tests/support.h"
#include "viewer/script.h"

using namespace stenomap;
using namespace stenomap::viewer;

TEST_CASE("a script parses to its actions with their lines") {
  test::TempDir dir;
  test::write_file(dir / "s.yaml", R"(actions:
  - set: {delta: 0.3, camera: [10, 20, 1.5]}
  - drag: {pane: 3d, from: [0.5, 0.5], to: [0.75, 0.5], button: right}
  - brush: {axis: std, from: 10, to: 60}
  - roi: {pane: coronal, from: [3, 4], to: [20, 30]}
  - invert: radius
  - kmeans: {k: 5, cluster: 2}
  - wait: 7
  - save_state: out/state.yaml
  - screenshot: out/shot.png
)");
  Script s = load_script(dir / "s.yaml");
  REQUIRE(s.actions.size() == 9);
  using K = ScriptAction::Kind;
  CHECK(s.actions[0].kind == K::Set);
  CHECK(s.actions[0].set == std::vector<std::pair<std::string, std::string>>{{"delta", "0.3"}, {"camera", "10,20,1.5"}});
  CHECK(s.actions[1].kind == K::Drag);
  CHECK(s.actions[1].button == 1);
  CHECK(s.actions[1].to == std::array<double, 2>{0.75, 0.5});
  CHECK(s.actions[1].line == 3);
  CHECK(s.actions[2].axis == "std");
  CHECK(s.actions[2].to[0] == 60);
  CHECK(s.actions[3].pane == "coronal");
  CHECK(s.actions[4].axis == "radius");
  CHECK(s.actions[5].count == 5);
  CHECK(s.actions[5].cluster == 2);
  CHECK(s.actions[6].count == 7);
  CHECK(s.actions[8].path == "out/shot.png");
  CHECK(s.where(s.actions[8]) == dir / "s.yaml:10");
}

TEST_CASE("script errors name the file, the line and what was expected") {
  test::TempDir dir;
  auto error_of = [&](const std::string& body) {
    test::write_file(dir / "bad.yaml", "actions:\n" + body);
    try {
      load_script(dir / "bad.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("  - wait: 1\n  - sreenshot: a.png\n"), Catch::Contains("bad.yaml:3") && Catch::Contains("did you mean 'screenshot'"));
  CHECK_THAT(error_of("  - drag: {pane: 4d, from: [0, 0], to: [1, 1]}\n"), Catch::Contains("expected one of: 3d, axial"));
  CHECK_THAT(error_of("  - drag: {pane: 3d, from: [0, 2], to: [1, 1]}\n"), Catch::Contains("pane fractions in [0,1]"));
  CHECK_THAT(error_of("  - roi: {pane: pcp, from: [0, 0], to: [1, 1]}\n"), Catch::Contains("axial, coronal, sagittal"));
  CHECK_THAT(error_of("  - kmeans: {k: 1}\n"), Catch::Contains("between 2 and 16"));
  CHECK_THAT(error_of("  - tf_point: {index: 0, to: [100, 1.5]}\n"), Catch::Contains("alpha in [0,1]"));
  CHECK_THAT(error_of("  - click: {pane: 3d, at: [0.5, 0.5], button: fourth}\n"), Catch::Contains("left, right or middle"));
  CHECK_THAT(error_of("  - drag: {pane: 3d, from: [0, 0], to: [1, 1], speed: 2}\n"), Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(load_script(dir / "none.yaml"), Catch::Contains("no such script file"));
}
