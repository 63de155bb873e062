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

// Where the plot puts its axes, in image pixels: axis a at x = axis_x[a]; a value at
// position t on its axis (0 = bottom, 1 = top) at y(t). Viewers map the mouse with it.
struct PcpFrame {
  std::vector<double> axis_x;
  double top = 0, bottom = 0;  // y of t = 1 and of t = 0
  double y(double t) const { return top + (1.0 - t) * (bottom - top); }
  double t(double y) const;    // the inverse, clamped to [0,1]
};
PcpFrame pcp_frame(const PcpLayout& layout, size_t axes);
// The position t of a value on its axis (inversion applied, clamped), and its inverse.
double pcp_position(const PcpAxis& a, double value);
double pcp_value(const PcpAxis& a, double t);

// An 8-bit BGR image (OpenCV order). `brush` ranges, when given, are outlined on their axes.
cv::Mat draw_parallel_coordinates(const FeatureTable& t, const PcpLayout& layout, const RowSelection& selected,
                                  const std::array<float, 3>& highlight_rgb,
                                  const std::map<std::string, std::array<double, 2>>& brush = {});

// Writes an OpenCV image as PNG atomically; errors name the file.
void write_png(const cv::Mat& image, const std::string& path);

}  // namespace stenomap::texture
