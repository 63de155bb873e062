#include <catch2/catch.hpp>
#include <algorithm>
#include <random>

#include "framework/util/results.h"
#include "methods/texture/features.h"
#include "tests/support.h"

using namespace stenomap;
using namespace stenomap::texture;

namespace {

// A cube of 40^3: mean 100 everywhere, noise sigma 3, but sigma 20 inside a ball of
// radius 9 at the centre: same mean, different texture. The mask is a slab through it.
struct Textured {
  Volume<float> image;
  Volume<uint8_t> mask, inside;
};

Textured textured_ball() {
  Geometry g;
  g.size = {40, 40, 40};
  g.spacing = {0.8, 0.8, 1.2};
  Textured t{Volume<float>(g), Volume<uint8_t>(g), Volume<uint8_t>(g)};
  std::mt19937 rng(9);
  std::normal_distribution<float> quiet(100.0f, 3.0f), rough(100.0f, 20.0f);
  for (int z = 0; z < 40; ++z)
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        bool in = (x - 20) * (x - 20) + (y - 20) * (y - 20) + (z - 20) * (z - 20) <= 81;
        t.image(x, y, z) = in ? rough(rng) : quiet(rng);
        t.inside(x, y, z) = in;
        t.mask(x, y, z) = z >= 18 && z <= 22;
      }
  return t;
}

double median(std::vector<float> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("features are computed only at the selected voxels, one row each, in the declared columns", "[features]") {
  Textured t = textured_ball();
  FeatureTable table = compute_features(t.image, t.mask, FeatureOptions{});
  REQUIRE(table.rows() == mask_voxels(t.mask).size());
  REQUIRE(table.columns == feature_columns());
  REQUIRE(std::is_sorted(table.voxels.begin(), table.voxels.end()));
  for (uint64_t v : table.voxels) REQUIRE(t.mask[v] == 1);
  for (float r : table.column("radius")) REQUIRE((r >= 1 && r <= 6));
}

TEST_CASE("a region with the surroundings' mean but rougher texture stands out in std and entropy", "[features]") {
  Textured t = textured_ball();
  FeatureTable table = compute_features(t.image, t.mask, FeatureOptions{});
  std::vector<float> std_in, std_out, entropy_in, entropy_out, mean_in, mean_out;
  auto sd = table.column("std"), entropy = table.column("entropy"), mean = table.column("mean");
  for (size_t r = 0; r < table.rows(); ++r) {
    bool in = t.inside[table.voxels[r]];
    (in ? std_in : std_out).push_back(sd[r]);
    (in ? entropy_in : entropy_out).push_back(entropy[r]);
    (in ? mean_in : mean_out).push_back(mean[r]);
  }
  REQUIRE(median(mean_in) == Approx(100.0).margin(5.0));
  REQUIRE(median(mean_out) == Approx(100.0).margin(1.0));
  REQUIRE(median(std_in) > 3 * median(std_out));
  REQUIRE(median(entropy_in) > median(entropy_out) + 1.0);
}

TEST_CASE("features are deterministic and the binary table round-trips exactly", "[features]") {
  Textured t = textured_ball();
  FeatureOptions o;
  o.aggregation = Aggregation::Averaged;
  FeatureTable a = compute_features(t.image, t.mask, o), b = compute_features(t.image, t.mask, o);
  REQUIRE(a.values == b.values);
  test::TempDir dir;
  save_feature_table(a, dir / "f.sft");
  FeatureTable c = load_feature_table(dir / "f.sft");
  REQUIRE(c.voxels == a.voxels);
  REQUIRE(c.values == a.values);
  REQUIRE(c.columns == a.columns);
  REQUIRE(c.options == a.options);
  REQUIRE(c.geometry.same_grid(a.geometry));
  write_feature_csv(a, dir / "f.csv", o.to_json());
  std::string csv = test::read_file(dir / "f.csv");
  REQUIRE(csv.rfind("voxel,x,y,z,radius,mean,std,energy,contrast,correlation,homogeneity,entropy,idm\n", 0) == 0);
  REQUIRE(std::count(csv.begin(), csv.end(), '\n') == long(a.rows()) + 1);  // plain: header and rows
  REQUIRE(read_json(dir / "f.provenance.json")["provenance"]["config"] == o.to_json());
}

TEST_CASE("a truncated or foreign feature table is refused with the file named", "[features]") {
  test::TempDir dir;
  test::write_file(dir / "bad.sft", "not a table");
  REQUIRE_THROWS_WITH(load_feature_table(dir / "bad.sft"), Catch::Contains("bad.sft") && Catch::Contains("not a"));
  Textured t = textured_ball();
  save_feature_table(compute_features(t.image, t.mask, FeatureOptions{}), dir / "ok.sft");
  std::string bytes = test::read_file(dir / "ok.sft");
  test::write_file(dir / "cut.sft", bytes.substr(0, bytes.size() / 2));
  REQUIRE_THROWS_WITH(load_feature_table(dir / "cut.sft"), Catch::Contains("truncated"));
}
