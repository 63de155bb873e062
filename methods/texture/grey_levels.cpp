#include "methods/texture/grey_levels.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "framework/util/error.h"

namespace stenomap::texture {

DiscretisationMode discretisation_mode_from_string(const std::string& s) {
  if (s == "none") return DiscretisationMode::None;
  if (s == "bin_number") return DiscretisationMode::BinNumber;
  if (s == "bin_size") return DiscretisationMode::BinSize;
  throw usage_error("discretisation", "expected none, bin_number or bin_size, got '" + s + "'");
}

const char* to_string(DiscretisationMode m) {
  switch (m) {
    case DiscretisationMode::None: return "none";
    case DiscretisationMode::BinNumber: return "bin_number";
    case DiscretisationMode::BinSize: return "bin_size";
  }
  return "?";
}

namespace {

int level_count(const Discretisation& d, double lo, double hi) {
  switch (d.mode) {
    case DiscretisationMode::None: return int(std::lround(hi) - std::lround(lo)) + 1;
    case DiscretisationMode::BinNumber: return d.bins;
    case DiscretisationMode::BinSize: return int(std::floor((hi - lo) / d.bin_width)) + 1;
  }
  return 0;
}

double level_of(const Discretisation& d, double x, double lo, double hi) {
  switch (d.mode) {
    case DiscretisationMode::None: return double(std::lround(x) - std::lround(lo));
    case DiscretisationMode::BinNumber: return hi > lo ? std::floor(d.bins * (x - lo) / (hi - lo)) : 0.0;
    case DiscretisationMode::BinSize: return std::floor((x - lo) / d.bin_width);
  }
  return 0;
}

}  // namespace

GreyLevels discretise(const Volume<float>& image, const std::vector<size_t>& roi, const Discretisation& d) {
  if (roi.empty()) throw usage_error("discretisation", "the ROI has no voxels");
  if (d.mode == DiscretisationMode::BinNumber && (d.bins < 1 || d.bins > 256))
    throw usage_error("discretisation", "bins must be in 1..256, got " + std::to_string(d.bins));
  if (d.mode == DiscretisationMode::BinSize && !(d.bin_width > 0))
    throw usage_error("discretisation", "bin_width must be positive");
  GreyLevels g;
  auto [lo, hi] = std::minmax_element(roi.begin(), roi.end(), [&](size_t a, size_t b) { return image[a] < image[b]; });
  g.min = image[*lo];
  g.max = image[*hi];
  g.count = level_count(d, g.min, g.max);
  if (g.count < 1 || g.count > 256)
    throw usage_error("discretisation", "the ROI range [" + std::to_string(g.min) + ", " + std::to_string(g.max) +
                                            "] gives " + std::to_string(g.count) + " grey levels; at most 256 fit");
  g.levels = image.like<uint8_t>();
  double top = g.count - 1;
  tbb::parallel_for(size_t(0), image.voxels(), size_t(1) << 16, [&](size_t begin) {
    size_t end = std::min(image.voxels(), begin + (size_t(1) << 16));
    for (size_t i = begin; i < end; ++i)
      g.levels[i] = uint8_t(std::clamp(level_of(d, image[i], g.min, g.max), 0.0, top));
  });
  return g;
}

}  // namespace stenomap::texture
