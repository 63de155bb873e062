// --backend through the binary: gl gives the CPU's map and lesions (to float rounding)
// and says so in the sidecar; auto is cpu without a GPU; a wrong name is one clear error.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>

#include "framework/io/image_io.h"
#include "framework/render/gl_compute.h"
#include "tests/support.h"

using namespace stenomap;

TEST_CASE("map --backend gl equals --backend cpu and records the backend in its sidecar", "[cli][gl]") {
  test::TempDir t;
  REQUIRE(test::run_cli("phantom three_stenoses -o " + t.path.string() + " --set noise_hu=20 --set length_mm=30").exit_code == 0);
  const std::string ct = t / "three_stenoses.mha";
  for (const char* backend : {"cpu", "gl", "auto"}) {
    INFO(backend);
    auto r = test::run_cli("--quiet map " + ct + " --measure stenosis_map --backend " + backend + " -o " + (t / (std::string(backend) + ".mha")));
    REQUIRE(r.exit_code == 0);
  }
  const Volume<float> cpu = read_volume<float>(t / "cpu.mha"), gl = read_volume<float>(t / "gl.mha");
  double diff = 0;
  for (size_t i = 0; i < cpu.voxels(); ++i) diff = std::max(diff, double(std::abs(cpu[i] - gl[i])));
  CHECK(diff < 1e-3);
  auto backend_of = [&](const char* name) {
    return nlohmann::json::parse(test::read_file(t / (std::string(name) + ".mha.json")))["provenance"]["config"]["backend"].get<std::string>();
  };
  CHECK(backend_of("gl") == "gl");
  CHECK(backend_of("cpu") == "cpu");
  CHECK(backend_of("auto") == (render::gl_gpu_available() ? "gl" : "cpu"));

  // The lumen detector: its mask's smoothing on the GPU, the same lesions.
  for (const char* backend : {"cpu", "gl"})
    REQUIRE(test::run_cli("--quiet lesions " + ct + " --backend " + backend + " -o " + (t / (std::string(backend) + ".lesions.json"))).exit_code == 0);
  const auto cpu_lesions = nlohmann::json::parse(test::read_file(t / "cpu.lesions.json"))["lesions"];
  const auto gl_lesions = nlohmann::json::parse(test::read_file(t / "gl.lesions.json"))["lesions"];
  CHECK(cpu_lesions.size() == 3);
  REQUIRE(gl_lesions.size() == cpu_lesions.size());
  for (size_t i = 0; i < cpu_lesions.size(); ++i) CHECK(gl_lesions[i]["degree_percent"].get<double>() == Approx(cpu_lesions[i]["degree_percent"].get<double>()).margin(0.1));

  auto bad = test::run_cli("--quiet map " + ct + " --backend cuda -o " + (t / "x.mha"));
  CHECK(bad.exit_code != 0);
  CHECK_THAT(bad.output, Catch::Contains("--backend") && Catch::Contains("cuda"));
}

TEST_CASE("the regression sweep (three_stenoses, coronary_tree, test9) scores the same on the GL engine", "[cli][gl][sweep]") {
  // Issue 17's check on the test9 suite: the stenosis map's thresholded regions give the
  // same E_FP, E_FN, detected and true regions per dataset, so results.csv is
  // byte-identical (about 60 s on llvmpipe, 12 s on the CPU).
  test::TempDir t;
  const std::string experiment = std::string(STENOMAP_SOURCE_DIR) + "/experiments/regression.yaml";
  for (const char* backend : {"cpu", "gl"})
    REQUIRE(test::run_cli("--quiet sweep " + experiment + " --backend " + backend + " -o " + (t / backend)).exit_code == 0);
  const std::string cpu = test::read_file(t / "cpu/results.csv"), gl = test::read_file(t / "gl/results.csv");
  CHECK(std::count(cpu.begin(), cpu.end(), '\n') == 12);  // header + 11 datasets
  CHECK(cpu == gl);
}
