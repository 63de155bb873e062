#include "methods/texture/selection.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/core.hpp>

#include "framework/util/error.h"

namespace stenomap::texture {

std::array<int64_t, 6> roi_voxel_box(const RoiCube& roi, const Geometry& g) {
  std::array<double, 3> a = roi.min, b = roi.max;
  if (roi.millimetres) {
    a = g.to_index(roi.min);
    b = g.to_index(roi.max);
  }
  std::array<int64_t, 6> box{};
  for (int k = 0; k < 3; ++k) {
    double lo = std::min(a[k], b[k]), hi = std::max(a[k], b[k]);
    box[k] = std::clamp<int64_t>(int64_t(std::ceil(lo - 1e-9)), 0, g.size[k] - 1);
    box[k + 3] = std::clamp<int64_t>(int64_t(std::floor(hi + 1e-9)), 0, g.size[k] - 1);
    if (hi < 0 || lo > double(g.size[k] - 1))
      throw usage_error("selection.roi", fmt::format("the cube misses the volume ({}) on axis {}", g.describe(), k));
  }
  return box;
}

RowSelection select_roi(const FeatureTable& t, const RoiCube& roi) {
  auto box = roi_voxel_box(roi, t.geometry);
  int64_t nx = t.geometry.size[0], ny = t.geometry.size[1];
  RowSelection s(t.rows(), 0);
  for (size_t r = 0; r < t.rows(); ++r) {
    int64_t v = int64_t(t.voxels[r]);
    std::array<int64_t, 3> p{v % nx, (v / nx) % ny, v / (nx * ny)};
    bool in = true;
    for (int k = 0; k < 3; ++k) in = in && p[k] >= box[k] && p[k] <= box[k + 3];
    s[r] = in;
  }
  return s;
}

RowSelection select_brush(const FeatureTable& t, const std::map<std::string, std::array<double, 2>>& brush) {
  RowSelection s(t.rows(), 1);
  for (const auto& [axis, range] : brush) {
    size_t c = t.column_index(axis);
    for (size_t r = 0; r < t.rows(); ++r) s[r] = s[r] && t.at(r, c) >= range[0] && t.at(r, c) <= range[1];
  }
  return s;
}

Clusters kmeans_clusters(const FeatureTable& t, const std::vector<std::string>& axes, int k, uint64_t seed) {
  if (t.rows() < size_t(k))
    throw usage_error("selection.k", fmt::format("k = {} exceeds the {} analysed voxels", k, t.rows()));
  std::vector<size_t> cols;
  for (const auto& a : axes) cols.push_back(t.column_index(a));
  // z-scores, so that no axis dominates by its units
  std::vector<double> mean(cols.size(), 0), sd(cols.size(), 0);
  for (size_t j = 0; j < cols.size(); ++j) {
    for (size_t r = 0; r < t.rows(); ++r) mean[j] += t.at(r, cols[j]);
    mean[j] /= double(t.rows());
    for (size_t r = 0; r < t.rows(); ++r) sd[j] += std::pow(t.at(r, cols[j]) - mean[j], 2);
    sd[j] = std::sqrt(sd[j] / double(t.rows()));
    if (sd[j] == 0) sd[j] = 1;
  }
  cv::Mat data(int(t.rows()), int(cols.size()), CV_32F);
  for (size_t r = 0; r < t.rows(); ++r)
    for (size_t j = 0; j < cols.size(); ++j) data.at<float>(int(r), int(j)) = float((t.at(r, cols[j]) - mean[j]) / sd[j]);
  cv::Mat labels, centres;
  cv::theRNG().state = seed == 0 ? 0x9e3779b97f4a7c15ULL : seed;
  cv::kmeans(data, k, labels, cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4), 3,
             cv::KMEANS_PP_CENTERS, centres);
  std::vector<size_t> size(k, 0);
  for (int r = 0; r < labels.rows; ++r) ++size[labels.at<int>(r)];
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[a] > size[b]; });
  std::vector<int> rank_of_label(k);
  for (int i = 0; i < k; ++i) rank_of_label[order[i]] = i;
  Clusters c;
  c.axes = axes;
  c.rank.resize(t.rows());
  for (int r = 0; r < labels.rows; ++r) c.rank[r] = rank_of_label[labels.at<int>(r)];
  for (int i = 0; i < k; ++i) {
    c.sizes.push_back(size[order[i]]);
    std::vector<double> centre;
    for (size_t j = 0; j < cols.size(); ++j) centre.push_back(centres.at<float>(order[i], int(j)) * sd[j] + mean[j]);
    c.centres.push_back(centre);
  }
  return c;
}

RowSelection select_cluster(const Clusters& c, int rank) {
  if (rank < 0 || size_t(rank) >= c.sizes.size())
    throw usage_error("selection.cluster", fmt::format("rank {} is not one of the {} clusters", rank, c.sizes.size()));
  RowSelection s(c.rank.size());
  for (size_t r = 0; r < s.size(); ++r) s[r] = c.rank[r] == rank;
  return s;
}

int cluster_by_centre(const Clusters& c, const std::string& axis, bool highest) {
  auto it = std::find(c.axes.begin(), c.axes.end(), axis);
  if (it == c.axes.end()) throw usage_error("selection.cluster", "axis '" + axis + "' was not clustered");
  size_t j = size_t(it - c.axes.begin());
  int best = 0;
  for (int i = 1; i < int(c.centres.size()); ++i)
    if (highest ? c.centres[i][j] > c.centres[best][j] : c.centres[i][j] < c.centres[best][j]) best = i;
  return best;
}

Volume<uint8_t> selection_volume(const FeatureTable& t, const RowSelection& s) {
  Volume<uint8_t> v(t.geometry, 0);
  for (size_t r = 0; r < t.rows(); ++r)
    if (s[r]) v[t.voxels[r]] = 1;
  return v;
}

double dice(const Volume<uint8_t>& a, const Volume<uint8_t>& b) {
  if (a.voxels() != b.voxels()) throw usage_error("dice", "the volumes differ in size");
  size_t both = 0, na = 0, nb = 0;
  for (size_t i = 0; i < a.voxels(); ++i) {
    bool x = a[i] != 0, y = b[i] != 0;
    both += x && y;
    na += x;
    nb += y;
  }
  return na + nb == 0 ? 1.0 : 2.0 * double(both) / double(na + nb);
}

}  // namespace stenomap::texture
