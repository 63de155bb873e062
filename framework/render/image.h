#pragma once
// An 8-bit RGB image, rows top to bottom, what the renderers return and the CLI writes.
#include <cstdint>
#include <string>
#include <vector>

namespace stenomap::render {

struct Rgb {
  float r = 0, g = 0, b = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width*height*3, row-major, top row first

  Image() = default;
  Image(int w, int h, Rgb fill = {});
  uint8_t* pixel(int x, int y) { return rgb.data() + 3 * (static_cast<size_t>(y) * width + x); }
  const uint8_t* pixel(int x, int y) const { return rgb.data() + 3 * (static_cast<size_t>(y) * width + x); }
  void set(int x, int y, Rgb c);
};

// Drawing on an image (annotations of the reading views); all clip at the borders.
void blit(Image& dst, const Image& src, int x, int y);              // src's top-left at (x, y)
void draw_line(Image& image, int x0, int y0, int x1, int y1, Rgb colour);
void draw_text(Image& image, const std::string& text, int x, int baseline_y, Rgb colour, double scale = 0.4);

// [0,1] to 0..255, rounded to nearest and clamped (the same rule as an RGBA8 framebuffer).
uint8_t to_unorm8(float v);

// PNG through OpenCV imgcodecs, written atomically; errors name the file.
void write_png(const Image& image, const std::string& path);
Image read_png(const std::string& path);

// How far two images of the same size are apart, per channel on the 0..255 scale.
struct ImageDifference {
  double mean_abs = 0;            // mean absolute channel difference / 255
  double share_above = 0;         // share of pixels with any channel differing by more than `threshold`
  int max_abs = 0;                // largest channel difference, 0..255
  std::string describe() const;   // "mean |diff| 0.0031 (0.79/255), 0.12 % of pixels > 8/255, max 23/255"
};
ImageDifference compare(const Image& a, const Image& b, int threshold = 8);

}  // namespace stenomap::render
