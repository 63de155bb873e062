#include "methods/texture/features.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

#include "framework/util/error.h"

namespace stenomap::texture {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void require_same_grid(const Volume<float>& image, const Volume<uint8_t>& mask) {
  if (!image.geometry().same_grid(mask.geometry()))
    throw usage_error("mask", "its grid " + mask.geometry().describe() + " differs from the image's " +
                                  image.geometry().describe());
}

}  // namespace

nlohmann::json FeatureOptions::to_json() const {
  return {{"r_max", growing.r_max},
          {"alpha_normality", growing.alpha_normality},
          {"alpha_similarity", growing.alpha_similarity},
          {"discretisation", to_string(discretisation.mode)},
          {"bins", discretisation.bins},
          {"bin_width", discretisation.bin_width},
          {"aggregation", to_string(aggregation)},
          {"neighbourhood", neighbourhood_selected ? "selected" : "all"}};
}

const std::vector<std::string>& feature_columns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> v{"radius", "mean", "std"};
    for (const char* n : texture_feature_names()) v.emplace_back(n);
    return v;
  }();
  return c;
}

std::vector<size_t> mask_voxels(const Volume<uint8_t>& mask) {
  std::vector<size_t> out;
  for (size_t i = 0; i < mask.voxels(); ++i)
    if (mask[i]) out.push_back(i);
  return out;
}

namespace {

Box block_around(const Volume<uint8_t>& l, size_t voxel, int64_t r) {
  int64_t v = int64_t(voxel);
  std::array<int64_t, 3> p{v % l.nx(), (v / l.nx()) % l.ny(), v / (l.nx() * l.ny())};
  Box box;
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = std::max<int64_t>(0, p[k] - r);
    box.hi[k] = std::min<int64_t>(l.geometry().size[k] - 1, p[k] + r);
  }
  return box;
}

// The next block is the previous one moved by one voxel in x, unclipped on both sides.
bool slides(const Box& previous, const Box& next) {
  return next.lo[0] == previous.lo[0] + 1 && next.hi[0] == previous.hi[0] + 1 && next.lo[1] == previous.lo[1] &&
         next.hi[1] == previous.hi[1] && next.lo[2] == previous.lo[2] && next.hi[2] == previous.hi[2];
}

}  // namespace

// Runs of selected voxels along x with equal radii slide their block: two planes of
// pairs change instead of the whole block being recounted.
std::vector<TextureFeatures> block_texture(const GreyLevels& levels, const std::vector<size_t>& voxels,
                                           const std::vector<uint8_t>& radius, Aggregation a,
                                           const Volume<uint8_t>* within) {
  const Volume<uint8_t>& l = levels.levels;
  std::vector<TextureFeatures> out(voxels.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, voxels.size(), 64), [&](const tbb::blocked_range<size_t>& range) {
    GlcmCounts counts;
    counts.reset(levels.count, a);
    Box previous{};
    bool have_previous = false;
    for (size_t i = range.begin(); i < range.end(); ++i) {
      Box box = block_around(l, voxels[i], radius[i]);
      if (have_previous && voxels[i] == voxels[i - 1] + 1 && radius[i] == radius[i - 1] && slides(previous, box)) {
        count_plane_pairs(l, previous, previous.lo[0], -1, counts, within);
        count_plane_pairs(l, box, box.hi[0], +1, counts, within);
      } else {
        std::fill(counts.counts.begin(), counts.counts.end(), 0u);
        count_box_pairs(l, box, counts, within);
      }
      out[i] = glcm_features(counts, a);
      previous = box;
      have_previous = true;
    }
  });
  return out;
}

FeatureTable compute_features(const Volume<float>& image, const Volume<uint8_t>& mask, const FeatureOptions& options,
                              FeatureTimings* timings) {
  require_same_grid(image, mask);
  require_finite(image, "image");
  FeatureTimings t;
  std::vector<size_t> voxels = mask_voxels(mask);
  if (voxels.empty()) throw usage_error("feature mask", "selects no voxels (the 1D TF has zero opacity everywhere)");

  auto start = std::chrono::steady_clock::now();
  const Volume<uint8_t>* within = options.neighbourhood_selected ? &mask : nullptr;
  LocalStatistics stats = adaptive_growing(image, voxels, options.growing, within);
  t.growing_s = seconds_since(start);

  start = std::chrono::steady_clock::now();
  GreyLevels levels = discretise(image, voxels, options.discretisation);
  t.discretisation_s = seconds_since(start);

  start = std::chrono::steady_clock::now();
  std::vector<TextureFeatures> texture = block_texture(levels, voxels, stats.radius, options.aggregation, within);
  t.glcm_s = seconds_since(start);

  FeatureTable table;
  table.geometry = image.geometry();
  table.columns = feature_columns();
  table.options = options.to_json();
  table.voxels.assign(voxels.begin(), voxels.end());
  table.values.resize(voxels.size() * table.columns.size());
  for (size_t i = 0; i < voxels.size(); ++i) {
    float* row = &table.values[i * table.columns.size()];
    row[0] = stats.radius[i];
    row[1] = stats.mean[i];
    row[2] = stats.std[i];
    auto f = as_array(texture[i]);
    for (size_t k = 0; k < f.size(); ++k) row[3 + k] = float(f[k]);
  }
  if (timings) *timings = t;
  return table;
}

TextureFeatures roi_texture(const Volume<float>& image, const Volume<uint8_t>& mask, const Discretisation& d,
                            Aggregation a) {
  require_same_grid(image, mask);
  GreyLevels levels = discretise(image, mask_voxels(mask), d);
  GlcmCounts counts;
  counts.reset(levels.count, a);
  count_mask_pairs(levels.levels, mask, counts);
  return glcm_features(counts, a);
}

}  // namespace stenomap::texture
