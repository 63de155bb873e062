#include "framework/render/image.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"

namespace stenomap::render {

Image::Image(int w, int h, Rgb fill) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) set(x, y, fill);
}

void Image::set(int x, int y, Rgb c) {
  uint8_t* p = pixel(x, y);
  p[0] = to_unorm8(c.r);
  p[1] = to_unorm8(c.g);
  p[2] = to_unorm8(c.b);
}

uint8_t to_unorm8(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

void write_png(const Image& image, const std::string& path) {
  if (full_extension(path) != ".png") throw usage_error(path, "expected an output file ending in .png");
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  write_atomically(path, [&](const std::string& tmp) {
    if (!cv::imwrite(tmp, bgr)) throw runtime_error(path, "could not write the PNG file");
  });
}

Image read_png(const std::string& path) {
  if (!is_regular_file_path(path)) throw runtime_error(path, "no such file");
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw runtime_error(path, "not a readable PNG image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Image image;
  image.width = rgb.cols;
  image.height = rgb.rows;
  image.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return image;
}

std::string ImageDifference::describe() const {
  return fmt::format("mean |diff| {:.4f} ({:.2f}/255), {:.2f} % of pixels > threshold, max {}/255", mean_abs,
                     mean_abs * 255, share_above * 100, max_abs);
}

ImageDifference compare(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height)
    throw runtime_error("image comparison", fmt::format("sizes differ: {}x{} and {}x{}", a.width, a.height, b.width, b.height));
  ImageDifference d;
  size_t pixels = static_cast<size_t>(a.width) * a.height, above = 0;
  double sum = 0;
  for (size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      int diff = std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c]));
      sum += diff;
      worst = std::max(worst, diff);
    }
    d.max_abs = std::max(d.max_abs, worst);
    if (worst > threshold) ++above;
  }
  d.mean_abs = pixels ? sum / (3.0 * pixels * 255.0) : 0;
  d.share_above = pixels ? double(above) / pixels : 0;
  return d;
}

void blit(Image& dst, const Image& src, int x, int y) {
  for (int j = 0; j < src.height; ++j)
    for (int i = 0; i < src.width; ++i) {
      const int X = x + i, Y = y + j;
      if (X < 0 || Y < 0 || X >= dst.width || Y >= dst.height) continue;
      std::copy_n(src.pixel(i, j), 3, dst.pixel(X, Y));
    }
}

void draw_line(Image& image, int x0, int y0, int x1, int y1, Rgb c) {
  cv::Mat m(image.height, image.width, CV_8UC3, image.rgb.data());
  cv::line(m, {x0, y0}, {x1, y1}, cv::Scalar(to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b)), 1, cv::LINE_8);
}

void draw_text(Image& image, const std::string& text, int x, int baseline_y, Rgb c, double scale) {
  cv::Mat m(image.height, image.width, CV_8UC3, image.rgb.data());  // RGB order: the scalar is (r, g, b)
  cv::putText(m, text, {x, baseline_y}, cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b)), 1, cv::LINE_AA);
}

}  // namespace stenomap::render
