// `stenomap phantom`: writes the five files per dataset; bad input gives one error
// line, exit 2 and no files.
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/support.h"

using namespace stenomap;

TEST_CASE("stenomap phantom writes the image, truth, vessel mask, segments and JSON", "[phantoms][cli]") {
  test::TempDir t;
  auto r = test::run_cli("--quiet phantom blob_and_line -o " + (t / "out") + " --set noise_hu=20 --seed 3");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("wrote blob_and_line"));
  for (const char* ext : {".mha", ".truth.mha", ".vessel.mha", ".segments.mha", ".json"})
    CHECK(std::filesystem::exists(t / (std::string("out/blob_and_line") + ext)));
  auto help = test::run_cli("phantom --help");
  CHECK_THAT(help.output, Catch::Contains("Example:"));
  auto list = test::run_cli("list phantoms");
  for (const char* name : {"blob_and_line", "three_stenoses", "coronary_tree", "brain_tumor_like", "test9", "eval10", "challenge18",
                           "noise_scale", "diameter_mm"})
    CHECK_THAT(list.output, Catch::Contains(name));
  auto bench = test::run_cli("--quiet phantom three_stenoses --bench");
  CHECK(bench.exit_code == 0);
  CHECK_THAT(bench.output, Catch::Contains("bench: 1 dataset(s)"));
}

TEST_CASE("stenomap phantom refuses bad input with one line and no output", "[phantoms][cli]") {
  test::TempDir t;
  test::write_file(t / "bad.yaml", "name: x\nsize: [10, 10, 10]\nvessels:\n  - name: v\n    radius: 2\n");
  struct Case {
    std::string args, mentions;
  };
  const Case cases[] = {
      {"phantom three_stenoses -o " + (t / "o1") + " --set diameter=3", "--set diameter"},
      {"phantom three_stenoses -o " + (t / "o2") + " --set obstructions=0.5,1.3", "obstructions"},
      {"phantom three_stenosis -o " + (t / "o3"), "did you mean 'three_stenoses'"},
      {"phantom " + (t / "bad.yaml") + " -o " + (t / "o4"), "bad.yaml:5:5: unknown key 'radius'"},
      {"phantom three_stenoses", "-o"},
  };
  for (const auto& c : cases) {
    auto r = test::run_cli(c.args);
    INFO(c.args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::StartsWith("stenomap: error: ") && Catch::Contains(c.mentions));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
  for (const char* dir : {"o1", "o2", "o3", "o4"}) CHECK(!std::filesystem::exists(t / dir));
}
