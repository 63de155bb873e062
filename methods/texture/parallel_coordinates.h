#pragma once
// The parallel-coordinates plot of a feature table (§4.4, Figure 4.5), drawn so that
// millions of polylines stay legible and the image is deterministic: per adjacent axis
// pair the rows are binned into a bins x bins histogram of (bin on the left axis, bin on
// the right axis); each non-empty cell is one line segment whose colour encodes
// log(1 + count) / log(1 + max count), drawn from sparse to dense. The selection is a
// second layer in the highlight colour on top of the context.
#include <array>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "methods/texture/explore_config.h"
#include "methods/texture/feature_table.h"
#include "methods/texture/selection.h"

namespace stenomap::texture {

struct PcpAxis {
  std::string name;
  double lo = 0, hi = 1;  // the value at the bottom and top (swapped when inverted)
  bool inverted = false;
  size_t column = 0;
};

// Axes in the layout's order, with the configured range or the data's min and max.
std::vector<PcpAxis> pcp_axes(const FeatureTable& t, const PcpLayout& layout);

// An 8-bit BGR image (OpenCV order). `brush` ranges, when given, are outlined on their axes.
cv::Mat draw_parallel_coordinates(const FeatureTable& t, const PcpLayout& layout, const RowSelection& selected,
                                  const std::array<float, 3>& highlight_rgb,
                                  const std::map<std::string, std::array<double, 2>>& brush = {});

// Writes an OpenCV image as PNG atomically; errors name the file.
void write_png(const cv::Mat& image, const std::string& path);

}  // namespace stenomap::texture
