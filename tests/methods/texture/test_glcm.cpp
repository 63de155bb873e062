#include <catch2/catch.hpp>
#include <algorithm>
#include <map>
#include <random>
#include <string>

#include "framework/io/image_io.h"
#include "methods/texture/features.h"

using namespace stenomap;
using namespace stenomap::texture;

namespace {

// Figure 4.4 (a): the 4x4 test image with grey levels 0..3, as one z slice.
Volume<uint8_t> figure_4_4_image() {
  const int pixels[4][4] = {{0, 0, 1, 1}, {0, 0, 1, 1}, {0, 2, 2, 2}, {2, 2, 3, 3}};
  Geometry g;
  g.size = {4, 4, 1};
  Volume<uint8_t> v(g);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) v(x, y, 0) = uint8_t(pixels[y][x]);
  return v;
}

std::vector<uint32_t> symmetric(const GlcmCounts& c, int d) {
  std::vector<uint32_t> s(16);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) s[i * 4 + j] = c.matrix(d)[i * 4 + j] + c.matrix(d)[j * 4 + i];
  return s;
}

std::string ibsi(const std::string& file) { return std::string(STENOMAP_SOURCE_DIR) + "/tests/data/ibsi_phantom/" + file; }

// The IBSI reference values of tests/data/ibsi_phantom/README.md (3D, 13 directions).
const std::map<std::string, std::map<std::string, double>> kIbsiReference{
    {"averaged",
     {{"energy", 0.303}, {"contrast", 5.32}, {"correlation", 0.157}, {"homogeneity", 0.677}, {"idm", 0.618},
      {"entropy", 2.40}}},
    {"merged",
     {{"energy", 0.291}, {"contrast", 5.12}, {"correlation", 0.183}, {"homogeneity", 0.688}, {"idm", 0.631},
      {"entropy", 2.57}}}};

}  // namespace

TEST_CASE("GLCM counts of Figure 4.4 at 0 and 90 degrees match the dissertation (Eq. 4.1)", "[glcm]") {
  Volume<uint8_t> image = figure_4_4_image();
  GlcmCounts c;
  c.reset(4, Aggregation::Averaged);
  count_box_pairs(image, Box{{0, 0, 0}, {3, 3, 0}}, c);
  // Direction 0 is (1,0,0): theta = 0 (Figure 4.4 c); direction 1 is (0,1,0): 90 degrees (e).
  REQUIRE(symmetric(c, 0) == std::vector<uint32_t>{4, 2, 1, 0, 2, 4, 0, 0, 1, 0, 6, 1, 0, 0, 1, 2});
  REQUIRE(symmetric(c, 1) == std::vector<uint32_t>{6, 0, 2, 0, 0, 4, 2, 0, 2, 2, 2, 2, 0, 0, 2, 0});
  REQUIRE(glcm_directions()[0] == std::array<int, 3>{1, 0, 0});
  REQUIRE(glcm_directions()[1] == std::array<int, 3>{0, 1, 0});
}

TEST_CASE("a constant block has energy 1, entropy 0, contrast 0, homogeneity, idm and correlation 1", "[glcm]") {
  Geometry g;
  g.size = {5, 5, 5};
  Volume<uint8_t> flat(g, 2);
  GlcmCounts c;
  c.reset(4, Aggregation::Merged);
  count_box_pairs(flat, Box{{0, 0, 0}, {4, 4, 4}}, c);
  TextureFeatures f = glcm_features(c, Aggregation::Merged);
  REQUIRE(f.energy == Approx(1.0));
  REQUIRE(f.entropy == Approx(0.0).margin(1e-12));
  REQUIRE(f.contrast == Approx(0.0).margin(1e-12));
  REQUIRE(f.homogeneity == Approx(1.0));
  REQUIRE(f.idm == Approx(1.0));
  REQUIRE(f.correlation == Approx(1.0));
}

TEST_CASE("alternating x stripes of levels 0 and 1: contrast 1 along x, 0 along y, averaged over directions",
          "[glcm]") {
  Geometry g;
  g.size = {8, 8, 8};
  Volume<uint8_t> stripes(g);
  for (size_t i = 0; i < stripes.voxels(); ++i) stripes[i] = uint8_t((i % 8) % 2);
  GlcmCounts c;
  c.reset(2, Aggregation::Averaged);
  count_box_pairs(stripes, Box{{0, 0, 0}, {7, 7, 7}}, c);
  GlcmCounts x_only, y_only;
  for (auto* m : {&x_only, &y_only}) m->reset(2, Aggregation::Merged);
  std::copy(c.matrix(0), c.matrix(0) + 4, x_only.counts.begin());
  std::copy(c.matrix(1), c.matrix(1) + 4, y_only.counts.begin());
  TextureFeatures fx = glcm_features(x_only, Aggregation::Merged), fy = glcm_features(y_only, Aggregation::Merged);
  REQUIRE(fx.contrast == Approx(1.0));
  REQUIRE(fx.correlation == Approx(-1.0));
  REQUIRE(fx.entropy == Approx(1.0));  // P(0,1) = P(1,0) = 1/2
  REQUIRE(fy.contrast == Approx(0.0).margin(1e-12));
  REQUIRE(fy.entropy == Approx(1.0));  // P(0,0) = P(1,1) = 1/2
  // 9 of the 13 directions step in x (contrast 1), 4 do not (contrast 0).
  REQUIRE(glcm_features(c, Aggregation::Averaged).contrast == Approx(9.0 / 13.0));
}

TEST_CASE("whole-ROI features of the IBSI digital phantom match the IBSI reference within 1 %", "[glcm][peer]") {
  Volume<float> image = read_volume<float>(ibsi("Phantom.nrrd"));
  Volume<uint8_t> mask = read_volume<uint8_t>(ibsi("Phantom-label.nrrd"));
  Discretisation none;
  none.mode = DiscretisationMode::None;
  for (const auto& [aggregation, reference] : kIbsiReference) {
    auto values = as_array(roi_texture(image, mask, none, aggregation_from_string(aggregation)));
    for (size_t k = 0; k < values.size(); ++k) {
      INFO(aggregation << " " << texture_feature_names()[k] << " = " << values[k]);
      REQUIRE(values[k] == Approx(reference.at(texture_feature_names()[k])).epsilon(0.01));
    }
  }
}

TEST_CASE("fixed bin number and fixed bin size discretise the ROI range as IBSI defines", "[glcm]") {
  Geometry g;
  g.size = {5, 1, 1};
  Volume<float> v(g);
  const float values[5] = {0, 2.5, 5, 9.99f, 10};
  for (int i = 0; i < 5; ++i) v[i] = values[i];
  std::vector<size_t> roi{0, 1, 2, 3, 4};
  Discretisation bins;
  bins.bins = 4;
  GreyLevels fbn = discretise(v, roi, bins);
  REQUIRE(fbn.count == 4);
  REQUIRE(std::vector<int>(fbn.levels.begin(), fbn.levels.end()) == std::vector<int>{0, 1, 2, 3, 3});
  Discretisation width;
  width.mode = DiscretisationMode::BinSize;
  width.bin_width = 2.5;
  GreyLevels fbs = discretise(v, roi, width);
  REQUIRE(fbs.count == 5);
  REQUIRE(std::vector<int>(fbs.levels.begin(), fbs.levels.end()) == std::vector<int>{0, 1, 2, 3, 4});
  Discretisation none;
  none.mode = DiscretisationMode::None;
  v[4] = 1000;
  REQUIRE_THROWS_WITH(discretise(v, roi, none), Catch::Contains("at most 256 fit"));
}

TEST_CASE("sliding blocks along x give exactly the features of recounting every block", "[glcm]") {
  Geometry g;
  g.size = {23, 12, 9};
  Volume<float> image(g);
  Volume<uint8_t> mask(g);
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> value(0, 50);
  std::bernoulli_distribution keep(0.8);
  for (size_t i = 0; i < image.voxels(); ++i) {
    image[i] = value(rng);
    mask[i] = keep(rng);
  }
  std::vector<size_t> voxels = mask_voxels(mask);
  std::vector<uint8_t> radius;
  for (size_t v : voxels) radius.push_back(uint8_t(1 + (v / 23) % 3 + (v % 23 > 15 ? 1 : 0)));  // runs and changes
  Discretisation d;
  d.bins = 5;
  GreyLevels levels = discretise(image, voxels, d);
  for (Aggregation a : {Aggregation::Merged, Aggregation::Averaged})
    for (const Volume<uint8_t>* within : std::vector<const Volume<uint8_t>*>{nullptr, &mask}) {
      std::vector<TextureFeatures> fast = block_texture(levels, voxels, radius, a, within);
      GlcmCounts c;
      for (size_t i = 0; i < voxels.size(); ++i) {
        int64_t v = int64_t(voxels[i]), r = radius[i];
        std::array<int64_t, 3> p{v % 23, (v / 23) % 12, v / (23 * 12)};
        Box box;
        for (int k = 0; k < 3; ++k) {
          box.lo[k] = std::max<int64_t>(0, p[k] - r);
          box.hi[k] = std::min<int64_t>(g.size[k] - 1, p[k] + r);
        }
        c.reset(levels.count, a);
        count_box_pairs(levels.levels, box, c, within);
        REQUIRE(as_array(fast[i]) == as_array(glcm_features(c, a)));
      }
    }
}
