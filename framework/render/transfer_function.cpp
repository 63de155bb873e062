#include "framework/render/transfer_function.h"

#include <algorithm>
#include <cmath>

namespace stenomap::render {
namespace {

template <class Point, class Value>
Value piecewise_linear(const std::vector<Point>& points, double x, Value (*value)(const Point&), Value empty) {
  if (points.empty()) return empty;
  if (x <= points.front().x) return value(points.front());
  if (x >= points.back().x) return value(points.back());
  auto hi = std::upper_bound(points.begin(), points.end(), x, [](double v, const Point& p) { return v < p.x; });
  auto lo = hi - 1;
  double t = hi->x > lo->x ? (x - lo->x) / (hi->x - lo->x) : 1.0;
  Value a = value(*lo), b = value(*hi);
  for (size_t i = 0; i < a.size(); ++i) a[i] = static_cast<float>(a[i] + t * (b[i] - a[i]));
  return a;
}

std::array<float, 3> color_of(const ColorPoint& p) { return {p.r, p.g, p.b}; }
std::array<float, 1> alpha_of(const OpacityPoint& p) { return {p.alpha}; }

}  // namespace

Rgba TransferFunction1D::evaluate(double x) const {
  auto c = piecewise_linear(colors, x, color_of, std::array<float, 3>{1, 1, 1});
  auto a = piecewise_linear(opacity, x, alpha_of, std::array<float, 1>{0});
  return {c[0], c[1], c[2], a[0]};
}

std::array<double, 2> TransferFunction1D::range() const {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : colors) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  for (const auto& p : opacity) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  if (!(lo < hi)) return {std::isfinite(lo) ? lo : 0.0, std::isfinite(lo) ? lo + 1.0 : 1.0};
  return {lo, hi};
}

TransferFunctionTable TransferFunctionTable::bake(const TransferFunction1D& tf, int n) {
  TransferFunctionTable t;
  auto r = tf.range();
  t.lo = r[0];
  t.hi = r[1];
  t.entries.resize(n);
  for (int i = 0; i < n; ++i) t.entries[i] = tf.evaluate(t.lo + (t.hi - t.lo) * i / (n - 1));
  return t;
}

Rgba TransferFunctionTable::lookup(float x) const {
  // The same arithmetic as a GL_LINEAR 1-D texture fetch at texture_coordinate(x).
  const int n = static_cast<int>(entries.size());
  float s = texture_coordinate(x) * n - 0.5f;
  s = std::clamp(s, 0.0f, float(n - 1));
  int i = std::min(static_cast<int>(s), n - 2);
  float f = s - i;
  const Rgba &a = entries[i], &b = entries[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), a.a + f * (b.a - a.a)};
}

float TransferFunctionTable::texture_coordinate(float x) const {
  const float n = static_cast<float>(entries.size());
  float u = std::clamp((x - float(lo)) / float(hi - lo), 0.0f, 1.0f);
  return (u * (n - 1) + 0.5f) / n;
}

}  // namespace stenomap::render
