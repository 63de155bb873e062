#pragma once
// A 1-D transfer function TF_c, TF_alpha of eq. (3.11): colour and opacity as piecewise
// linear functions of the intensity, x in the data's units (HU). Outside the control
// points the end values hold. Both ray casters evaluate it through the same baked
// lookup table, so they classify alike.
#include <array>
#include <string>
#include <vector>

namespace stenomap::render {

struct ColorPoint {
  double x;
  float r, g, b;
};
struct OpacityPoint {
  double x;
  float alpha;
};

struct Rgba {
  float r = 0, g = 0, b = 0, a = 0;
};

struct TransferFunction1D {
  std::string name;
  std::vector<ColorPoint> colors;     // sorted by x
  std::vector<OpacityPoint> opacity;  // sorted by x; empty means fully transparent

  Rgba evaluate(double x) const;  // exact piecewise-linear value
  // The x range covered by the control points (both lists together).
  std::array<double, 2> range() const;
};

// TF_c, TF_alpha sampled at `n` evenly spaced x over range() (entry i at lo + i*(hi-lo)/(n-1));
// read with linear interpolation between entries, clamped at the ends.
struct TransferFunctionTable {
  double lo = 0, hi = 1;
  std::vector<Rgba> entries;

  static TransferFunctionTable bake(const TransferFunction1D& tf, int n = 1024);
  Rgba lookup(float x) const;
  // Where x falls in the table as an OpenGL 1-D texture coordinate (texel centres).
  float texture_coordinate(float x) const;
};

}  // namespace stenomap::render
