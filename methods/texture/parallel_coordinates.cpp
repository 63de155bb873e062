#include "methods/texture/parallel_coordinates.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "framework/util/atomic_file.h"
#include "framework/util/error.h"

namespace stenomap::texture {

namespace {

constexpr int kLeft = 70, kRight = 70, kTop = 50, kBottom = 70;

struct Frame {
  int width, height, bins;
  std::vector<double> x;  // axis positions
  double y_of_bin(int b) const { return kTop + (1.0 - (b + 0.5) / bins) * (height - kTop - kBottom); }
  double y_of_fraction(double t) const { return kTop + (1.0 - t) * (height - kTop - kBottom); }
};

double fraction(const PcpAxis& a, double v) { return pcp_position(a, v); }

cv::Scalar bgr(const std::array<float, 3>& rgb) { return cv::Scalar(rgb[2] * 255, rgb[1] * 255, rgb[0] * 255); }

std::array<float, 3> mix(const std::array<float, 3>& a, const std::array<float, 3>& b, double t) {
  return {float(a[0] + (b[0] - a[0]) * t), float(a[1] + (b[1] - a[1]) * t), float(a[2] + (b[2] - a[2]) * t)};
}

// One density layer: the rows with selected[r] == want, from pale to full colour.
void draw_layer(cv::Mat& img, const Frame& f, const FeatureTable& t, const std::vector<PcpAxis>& axes,
                const RowSelection& selected, uint8_t want, const std::array<float, 3>& full) {
  const int bins = f.bins;
  std::vector<std::vector<int>> bin(axes.size(), std::vector<int>());
  for (size_t a = 0; a < axes.size(); ++a) {
    bin[a].reserve(t.rows());
    for (size_t r = 0; r < t.rows(); ++r)
      if (selected[r] == want)
        bin[a].push_back(std::min(bins - 1, int(fraction(axes[a], t.at(r, axes[a].column)) * bins)));
  }
  struct Cell {
    uint32_t count;
    int pair, left, right;
  };
  std::vector<Cell> cells;
  uint32_t max_count = 0;
  std::vector<uint32_t> hist(size_t(bins) * bins);
  for (size_t p = 0; p + 1 < axes.size(); ++p) {
    std::fill(hist.begin(), hist.end(), 0u);
    for (size_t i = 0; i < bin[p].size(); ++i) ++hist[size_t(bin[p][i]) * bins + bin[p + 1][i]];
    for (int i = 0; i < bins; ++i)
      for (int j = 0; j < bins; ++j)
        if (uint32_t c = hist[size_t(i) * bins + j]) {
          cells.push_back({c, int(p), i, j});
          max_count = std::max(max_count, c);
        }
  }
  std::stable_sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.count < b.count; });
  const std::array<float, 3> pale = mix(full, {1, 1, 1}, 0.8);
  const double norm = std::log1p(double(std::max(max_count, 1u)));
  for (const Cell& c : cells) {
    double d = std::log1p(double(c.count)) / norm;
    cv::Point a(int(std::lround(f.x[c.pair])), int(std::lround(f.y_of_bin(c.left))));
    cv::Point b(int(std::lround(f.x[c.pair + 1])), int(std::lround(f.y_of_bin(c.right))));
    cv::line(img, a, b, bgr(mix(pale, full, d)), 1, cv::LINE_AA);
  }
}

std::string label(double v) { return fmt::format("{:.4g}", v); }

}  // namespace

double PcpFrame::t(double y_px) const {
  return bottom > top ? std::clamp((bottom - y_px) / (bottom - top), 0.0, 1.0) : 0.5;
}

PcpFrame pcp_frame(const PcpLayout& layout, size_t axes) {
  PcpFrame f;
  for (size_t a = 0; a < axes; ++a)
    f.axis_x.push_back(axes < 2 ? layout.width / 2.0 : kLeft + double(a) * (layout.width - kLeft - kRight) / double(axes - 1));
  f.top = kTop;
  f.bottom = layout.height - kBottom;
  return f;
}

double pcp_position(const PcpAxis& a, double v) {
  double t = a.hi > a.lo ? (v - a.lo) / (a.hi - a.lo) : 0.5;
  t = std::clamp(t, 0.0, 1.0);
  return a.inverted ? 1.0 - t : t;
}

double pcp_value(const PcpAxis& a, double t) {
  t = std::clamp(t, 0.0, 1.0);
  if (a.inverted) t = 1.0 - t;
  return a.lo + t * (a.hi - a.lo);
}

std::vector<PcpAxis> pcp_axes(const FeatureTable& t, const PcpLayout& layout) {
  std::vector<PcpAxis> axes;
  for (const auto& name : layout.axes) {
    PcpAxis a;
    a.name = name;
    a.column = t.column_index(name);
    a.inverted = std::find(layout.inverted.begin(), layout.inverted.end(), name) != layout.inverted.end();
    if (auto it = layout.ranges.find(name); it != layout.ranges.end()) {
      a.lo = it->second[0];
      a.hi = it->second[1];
    } else if (t.rows() > 0) {
      a.lo = a.hi = t.at(0, a.column);
      for (size_t r = 0; r < t.rows(); ++r) {
        a.lo = std::min<double>(a.lo, t.at(r, a.column));
        a.hi = std::max<double>(a.hi, t.at(r, a.column));
      }
    }
    axes.push_back(a);
  }
  return axes;
}

cv::Mat draw_parallel_coordinates(const FeatureTable& t, const PcpLayout& layout, const RowSelection& selected,
                                  const std::array<float, 3>& highlight_rgb,
                                  const std::map<std::string, std::array<double, 2>>& brush) {
  std::vector<PcpAxis> axes = pcp_axes(t, layout);
  if (axes.size() < 2) throw usage_error("axes", "the plot needs at least two axes");
  if (selected.size() != t.rows()) throw usage_error("selection", "one flag per table row expected");
  Frame f{layout.width, layout.height, layout.bins, pcp_frame(layout, axes.size()).axis_x};
  cv::Mat img(layout.height, layout.width, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_layer(img, f, t, axes, selected, 0, {0.12f, 0.24f, 0.55f});
  draw_layer(img, f, t, axes, selected, 1, highlight_rgb);
  const cv::Scalar black(0, 0, 0), brush_colour = bgr(highlight_rgb);
  for (size_t a = 0; a < axes.size(); ++a) {
    int x = int(std::lround(f.x[a]));
    cv::line(img, {x, kTop}, {x, layout.height - kBottom}, black, 1);
    const PcpAxis& ax = axes[a];
    double top = ax.inverted ? ax.lo : ax.hi, bottom = ax.inverted ? ax.hi : ax.lo;
    auto centred = [&](const std::string& s, int y, double scale) {
      int base = 0;
      cv::Size sz = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
      cv::putText(img, s, {x - sz.width / 2, y}, cv::FONT_HERSHEY_SIMPLEX, scale, black, 1, cv::LINE_AA);
    };
    // names shrink to fit between their neighbours when the plot is narrow
    const std::string name = ax.name + (ax.inverted ? " (inv)" : "");
    const double room = axes.size() > 1 ? (f.x[1] - f.x[0]) - 6 : layout.width;
    const int name_width = cv::getTextSize(name, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, nullptr).width;
    centred(name, layout.height - kBottom + 40, std::clamp(0.5 * room / std::max(1, name_width), 0.3, 0.5));
    centred(label(bottom), layout.height - kBottom + 18, 0.4);
    centred(label(top), kTop - 10, 0.4);
    if (auto it = brush.find(ax.name); it != brush.end()) {
      int y0 = int(std::lround(f.y_of_fraction(fraction(ax, it->second[0]))));
      int y1 = int(std::lround(f.y_of_fraction(fraction(ax, it->second[1]))));
      cv::rectangle(img, {x - 6, std::min(y0, y1)}, {x + 6, std::max(y0, y1)}, brush_colour, 2);
    }
  }
  size_t n_selected = std::count(selected.begin(), selected.end(), uint8_t(1));
  cv::putText(img, fmt::format("{} voxels, {} selected", t.rows(), n_selected), {kLeft, 22}, cv::FONT_HERSHEY_SIMPLEX,
              0.5, black, 1, cv::LINE_AA);
  return img;
}

void write_png(const cv::Mat& image, const std::string& path) {
  write_atomically(path, [&](const std::string& tmp) {
    if (!cv::imwrite(tmp, image)) throw runtime_error(path, "cannot write the PNG");
  });
}

}  // namespace stenomap::texture
