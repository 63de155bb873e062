#include <catch2/catch.hpp>

#include "framework/io/image_io.h"
#include "framework/util/results.h"
#include "tests/support.h"

using namespace stenomap;

namespace {
std::string ibsi(const std::string& file) { return std::string(STENOMAP_SOURCE_DIR) + "/tests/data/ibsi_phantom/" + file; }
}  // namespace

TEST_CASE("stenomap texture writes the IBSI phantom's features under their keys within 1 % of IBSI", "[cli][peer]") {
  test::TempDir dir;
  const std::pair<const char*, std::array<double, 6>> cases[] = {
      {"averaged", {0.303, 5.32, 0.157, 0.677, 2.40, 0.618}}, {"merged", {0.291, 5.12, 0.183, 0.688, 2.57, 0.631}}};
  const char* keys[] = {"energy", "contrast", "correlation", "homogeneity", "entropy", "idm"};
  for (const auto& [aggregation, reference] : cases) {
    std::string out = dir / (std::string(aggregation) + ".json");
    auto r = test::run_cli("texture " + ibsi("Phantom.nrrd") + " --mask " + ibsi("Phantom-label.nrrd") +
                           " --aggregation " + aggregation + " --json " + out);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    nlohmann::json j = read_json(out);
    REQUIRE(j.contains("provenance"));
    for (int k = 0; k < 6; ++k) REQUIRE(j.at(keys[k]).get<double>() == Approx(reference[k]).epsilon(0.01));
  }
}

TEST_CASE("stenomap texture refuses a mask on another grid in one line and writes nothing", "[cli]") {
  test::TempDir dir;
  Geometry g;
  g.size = {3, 3, 3};
  write_volume(Volume<uint8_t>(g, 1), dir / "small.mha");
  auto r = test::run_cli("texture " + ibsi("Phantom.nrrd") + " --mask " + (dir / "small.mha") + " --json " +
                         (dir / "out.json"));
  REQUIRE(r.exit_code == 2);
  REQUIRE(r.output.find("stenomap: error: mask: its grid") != std::string::npos);
  REQUIRE_FALSE(std::filesystem::exists(dir / "out.json"));
}
