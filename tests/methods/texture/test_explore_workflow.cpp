// The Figure 4.9-4.10 workflow on a synthetic head: tissue of mean 100 and a ball of
// the same mean but four times the noise. A 1D TF cannot tell them apart; brushing the
// texture axes or k-means with k = 4 can.
#include <catch2/catch.hpp>
#include <iostream>
#include <random>

#include "framework/io/image_io.h"
#include "framework/util/results.h"
#include "tests/support.h"

using namespace stenomap;

namespace {

void write_head(const test::TempDir& dir) {
  Geometry g;
  g.size = {40, 40, 40};
  Volume<float> image(g);
  Volume<uint8_t> truth(g);
  std::mt19937 rng(21);
  std::normal_distribution<float> tissue(100.0f, 5.0f), tumour(100.0f, 20.0f);
  for (int z = 0; z < 40; ++z)
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        bool in = (x - 22) * (x - 22) + (y - 18) * (y - 18) + (z - 20) * (z - 20) <= 64;
        image(x, y, z) = in ? tumour(rng) : tissue(rng);
        truth(x, y, z) = in;
      }
  write_volume(image, dir / "head.mha");
  write_volume(truth, dir / "head.truth.mha");
}

const std::string kCommon = R"(tf1d:
  opacity: [[40, 0], [41, 0.3], [160, 0.3], [161, 0]]
features: {r_max: 4, bins: 16}
axes: [radius, mean, std, energy, contrast, homogeneity, entropy]
render: {width: 96, height: 96, backend: cpu}
pcp: {width: 600, height: 300, bins: 64}
)";

nlohmann::json explore(const test::TempDir& dir, const std::string& name, const std::string& selection,
                       const std::string& flags = "") {
  test::write_file(dir / (name + ".yaml"), kCommon + selection);
  auto r = test::run_cli("--quiet explore " + (dir / "head.mha") + " --truth " + (dir / "head.truth.mha") +
                         " --config " + (dir / (name + ".yaml")) + " -o " + (dir / name) + " " + flags);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  for (const char* f : {"pcp.png", "selection.mha", "mpr.png", "render.png", "summary.json", "features.sft"})
    REQUIRE(std::filesystem::exists(dir / (name + "/" + f)));
  return read_json(dir / (name + "/summary.json"));
}

}  // namespace

TEST_CASE("the 1D TF alone cannot separate the textured region; brushing std and k-means (k = 4) do, Dice >= 0.8",
          "[explore][workflow]") {
  test::TempDir dir;
  write_head(dir);
  nlohmann::json brush = explore(dir, "brush", "selection: {method: brush, brush: {std: [10, 1000]}}\n");
  nlohmann::json kmeans = explore(dir, "kmeans", "selection: {method: kmeans, k: 4, on: [std, entropy, energy], cluster: \"highest:std\"}\n");
  std::cout << "synthetic head: Dice 1D TF " << brush["dice_tf1d"] << ", brush " << brush["dice"] << ", k-means "
            << kmeans["dice"] << " (cluster sizes " << kmeans["selection"]["cluster_sizes"] << ")\n";
  REQUIRE(brush["dice_tf1d"].get<double>() < 0.1);
  REQUIRE(brush["dice"].get<double>() >= 0.8);
  REQUIRE(kmeans["dice"].get<double>() >= 0.8);
  REQUIRE(brush["provenance"]["config"]["selection"]["method"] == "brush");
}

TEST_CASE("explore reuses its cached features, writes the same selection again and the table as CSV on request", "[explore][workflow]") {
  test::TempDir dir;
  write_head(dir);
  std::string sel = "selection: {method: roi, roi: {min: [14, 10, 12], max: [30, 26, 28], unit: voxels}}\n";
  nlohmann::json first = explore(dir, "roi", sel);
  std::string labels = test::read_file(dir / "roi/selection.mha");
  nlohmann::json again = explore(dir, "roi", sel, "--csv");
  REQUIRE(first["features"]["cached"] == false);
  REQUIRE(again["features"]["cached"] == true);
  REQUIRE(again["selected_voxels"] == first["selected_voxels"]);
  REQUIRE(test::read_file(dir / "roi/selection.mha") == labels);
  std::string csv = test::read_file(dir / "roi/features.csv");
  REQUIRE(csv.rfind("voxel,x,y,z,radius,mean,std,energy,contrast,correlation,homogeneity,entropy,idm\n", 0) == 0);
  REQUIRE(size_t(std::count(csv.begin(), csv.end(), '\n')) == again["feature_voxels"].get<size_t>() + 1);
}

TEST_CASE("explore refuses a truth on another grid in one line", "[explore][workflow]") {
  test::TempDir dir;
  write_head(dir);
  Geometry g;
  g.size = {4, 4, 4};
  write_volume(Volume<uint8_t>(g), dir / "small.mha");
  test::write_file(dir / "c.yaml", kCommon + "selection: {method: kmeans}\n");
  auto r = test::run_cli("--quiet explore " + (dir / "head.mha") + " --truth " + (dir / "small.mha") + " --config " +
                         (dir / "c.yaml") + " -o " + (dir / "out"));
  REQUIRE(r.exit_code == 2);
  REQUIRE(r.output.find("stenomap: error: truth: its grid") != std::string::npos);
  REQUIRE_FALSE(std::filesystem::exists(dir / "out/summary.json"));
}

// Figures 4.9-4.10 on the built-in brain_tumor_like phantom, with the shipped configs.
TEST_CASE("on brain_tumor_like the 1D TF alone fails, the shipped k-means (k = 4) and brush configs reach Dice >= 0.8",
          "[explore][workflow][phantom]") {
  test::TempDir dir;
  for (const char* name : {"brain_tumor_kmeans", "brain_tumor_brush"}) {
    std::string config = std::string(STENOMAP_SOURCE_DIR) + "/experiments/explore/" + name + ".yaml";
    auto r = test::run_cli("--quiet explore --config " + config + " -o " + (dir / name));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    nlohmann::json s = read_json(dir / (std::string(name) + "/summary.json"));
    std::cout << name << ": Dice 1D TF " << s["dice_tf1d"] << ", selection " << s["dice"] << "\n";
    REQUIRE(s["source"] == "phantom:brain_tumor_like");
    REQUIRE(s["dice_tf1d"].get<double>() < 0.2);
    REQUIRE(s["dice"].get<double>() >= 0.8);
  }
}
