#include <catch2/catch.hpp>
#include <random>

#include "framework/registry/registry.h"
#include "framework/render/classification.h"
#include "methods/texture/parallel_coordinates.h"
#include "methods/texture/selection.h"

using namespace stenomap;
using namespace stenomap::texture;

namespace {

// A 10x10x10 grid, spacing 2 mm, origin 5 mm; every voxel a row with columns a and b:
// a = x, b = two groups (the voxels with z < 3 around 50, the rest around 0).
FeatureTable grid_table() {
  FeatureTable t;
  t.geometry.size = {10, 10, 10};
  t.geometry.spacing = {2, 2, 2};
  t.geometry.origin = {5, 5, 5};
  t.columns = {"a", "b"};
  std::mt19937 rng(4);
  std::normal_distribution<float> noise(0, 1);
  for (uint64_t v = 0; v < 1000; ++v) {
    t.voxels.push_back(v);
    t.values.push_back(float(v % 10));
    t.values.push_back((v / 100 < 3 ? 50.0f : 0.0f) + noise(rng));
  }
  return t;
}

size_t count(const RowSelection& s) { return size_t(std::count(s.begin(), s.end(), uint8_t(1))); }

}  // namespace

TEST_CASE("an ROI cube selects the same voxels given in voxels or in mm", "[explore][selection]") {
  FeatureTable t = grid_table();
  RoiCube voxels{{2, 3, 4}, {5, 6, 7}, false};
  RoiCube mm{{5 + 2 * 2, 5 + 3 * 2, 5 + 4 * 2}, {5 + 5 * 2, 5 + 6 * 2, 5 + 7 * 2}, true};
  RowSelection a = select_roi(t, voxels), b = select_roi(t, mm);
  REQUIRE(a == b);
  REQUIRE(count(a) == 4 * 4 * 4);
  REQUIRE_THROWS_WITH(select_roi(t, RoiCube{{20, 0, 0}, {30, 5, 5}, false}), Catch::Contains("misses the volume"));
}

TEST_CASE("brushing keeps the rows inside every brushed range", "[explore][selection]") {
  FeatureTable t = grid_table();
  REQUIRE(count(select_brush(t, {{"a", {2, 4}}})) == 300);
  REQUIRE(count(select_brush(t, {{"a", {2, 4}}, {"b", {25, 100}}})) == 90);
  REQUIRE_THROWS_WITH(select_brush(t, {{"c", {0, 1}}}), Catch::Contains("unknown; the table has a, b"));
}

TEST_CASE("k-means finds two separated groups, ranks clusters by size and is deterministic", "[explore][selection]") {
  FeatureTable t = grid_table();
  Clusters c = kmeans_clusters(t, {"b"}, 2, 7);
  REQUIRE(c.sizes == std::vector<size_t>{700, 300});
  REQUIRE(c.centres[0][0] == Approx(0.0).margin(0.2));
  REQUIRE(c.centres[1][0] == Approx(50.0).margin(0.2));
  RowSelection second = select_cluster(c, 1);
  for (size_t r = 0; r < t.rows(); ++r) REQUIRE(second[r] == (t.voxels[r] / 100 < 3));
  REQUIRE(kmeans_clusters(t, {"a", "b"}, 3, 7).rank == kmeans_clusters(t, {"a", "b"}, 3, 7).rank);
  REQUIRE_THROWS_WITH(select_cluster(c, 2), Catch::Contains("not one of the 2 clusters"));
  REQUIRE(cluster_by_centre(c, "b", true) == 1);
  REQUIRE(cluster_by_centre(c, "b", false) == 0);
}

TEST_CASE("Dice is 2|A and B| / (|A| + |B|)", "[explore][selection]") {
  Geometry g;
  g.size = {10, 1, 1};
  Volume<uint8_t> a(g), b(g);
  for (int i = 0; i < 4; ++i) a[i] = 1;      // 0..3
  for (int i = 2; i < 8; ++i) b[i] = 1;      // 2..7
  REQUIRE(dice(a, b) == Approx(2.0 * 2 / (4 + 6)));
  REQUIRE(dice(a, a) == 1.0);
}

TEST_CASE("parallel coordinates are deterministic and show the selection in the highlight colour", "[explore][pcp]") {
  FeatureTable t = grid_table();
  PcpLayout layout;
  layout.axes = {"a", "b"};
  layout.width = 400;
  layout.height = 300;
  layout.bins = 50;
  RowSelection none(t.rows(), 0), some = select_brush(t, {{"b", {25, 100}}});
  cv::Mat a = draw_parallel_coordinates(t, layout, some, {1, 0, 0}), b = draw_parallel_coordinates(t, layout, some, {1, 0, 0});
  REQUIRE(cv::norm(a, b, cv::NORM_INF) == 0);
  auto reddish = [](const cv::Mat& m) {
    size_t n = 0;
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x) {
        auto p = m.at<cv::Vec3b>(y, x);  // BGR
        n += p[2] > 200 && p[1] < 120 && p[0] < 120;
      }
    return n;
  };
  REQUIRE(reddish(a) > 100);
  REQUIRE(reddish(draw_parallel_coordinates(t, layout, none, {1, 0, 0})) == 0);
  // The selected rows (b near 50) end at the top of axis b: highlight pixels lie near the top.
  cv::Mat top = a(cv::Rect(layout.width - 80, 40, 20, 40)).clone();
  REQUIRE(reddish(top) > 0);
}

TEST_CASE("the multidim strategy colours selected voxels and keeps the 1D TF elsewhere", "[explore][tf]") {
  Geometry g;
  g.size = {2, 1, 1};
  Volume<uint8_t> labels(g);
  labels[1] = 1;
  render::ClassificationInputs in;
  in.selection = labels;
  auto strategy = render::make_strategy("multidim", {"highlight_color=0,1,0", "context_opacity=0.25"}, in);
  struct Context : render::SampleContext {
    float selected = 0;
    render::Rgba tf1d(float) const override { return {0.5f, 0.5f, 0.5f, 0.8f}; }
    float sample(size_t, const render::Vec3&) const override { return selected; }
  } ctx;
  render::Rgba rest = strategy->classify(1.0f, {0.25f, 0.5f, 0.5f}, ctx);
  REQUIRE(rest.r == 0.5f);
  REQUIRE(rest.a == Approx(0.2f));
  ctx.selected = 1;
  render::Rgba hit = strategy->classify(1.0f, {0.75f, 0.5f, 0.5f}, ctx);
  REQUIRE((hit.r == 0 && hit.g == 1 && hit.b == 0));
  REQUIRE(hit.a == Approx(0.8f));
  REQUIRE(strategy->volumes().at(0).voxels[1] == 255);
  REQUIRE_THROWS_WITH(render::make_strategy("multidim", {}, render::ClassificationInputs{}),
                      Catch::Contains("needs a selection"));
}
