#include "framework/render/cpr.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "framework/render/mpr.h"
#include "framework/util/error.h"
#include "framework/volume/interpolate.h"

namespace stenomap::render {
namespace {

using V = std::array<double, 3>;
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V add(const V& a, const V& b, double s = 1) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
V unit(const V& a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? V{a[0] / l, a[1] / l, a[2] / l} : a;
}
// The unit vector orthogonal to t closest to `want` (another axis when want is along t).
V orthogonal(const V& t, const V& want) {
  for (const V& w : {want, V{0, 1, 0}, V{0, 0, 1}, V{1, 0, 0}}) {
    const V n = add(w, t, -dot(w, t));
    if (dot(n, n) > 1e-8) return unit(n);
  }
  return {1, 0, 0};
}

Rgb blend(Rgb a, Rgb b, float t) { return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)}; }

Rgb shade(const Volume<float>& v, const CprOptions& o, const V& p) {
  const float lo = float(o.level - o.window / 2), width = float(o.window);
  const float grey = std::clamp((sample_linear(v, p) - lo) / width, 0.0f, 1.0f);
  Rgb c{grey, grey, grey};
  if (o.map) {
    const float degree = sample_linear(*o.map, p);
    if (degree >= o.map_floor) c = blend(c, degree_color(degree), o.map_opacity);
  }
  return c;
}

void check(const CprOptions& o) {
  if (!(o.pixel_mm > 0) || !(o.half_width_mm > 0)) throw usage_error("cpr", "expected a pixel size and half width > 0 mm");
  if (!(o.window > 0)) throw usage_error("--window", "expected a window width > 0 HU");
}

}  // namespace

CprPath::CprPath(std::vector<std::array<double, 3>> points_mm, std::array<double, 3> initial_normal)
    : points_(std::move(points_mm)) {
  const size_t n = points_.size();
  if (n < 2) throw usage_error("centreline", "a CPR needs a path of at least 2 points");
  arc_.assign(n, 0.0);
  frames_.assign(n, {});
  for (size_t k = 1; k < n; ++k) {
    const V d = sub(points_[k], points_[k - 1]);
    arc_[k] = arc_[k - 1] + std::sqrt(dot(d, d));
  }
  for (size_t k = 0; k < n; ++k) {
    Frame& f = frames_[k];
    f.p = points_[k];
    f.t = unit(sub(points_[std::min(k + 1, n - 1)], points_[k == 0 ? 0 : k - 1]));
    f.n = orthogonal(f.t, k == 0 ? initial_normal : frames_[k - 1].n);
    f.b = cross(f.t, f.n);
  }
}

CprPath::Frame CprPath::frame_at(double s) const {
  s = std::clamp(s, 0.0, length_mm());
  const size_t k = std::min<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin(), arc_.size() - 1);
  const size_t j = k == 0 ? 0 : k - 1;
  const double span = arc_[k] - arc_[j], f = span > 0 ? (s - arc_[j]) / span : 0.0;
  Frame out;
  out.p = add(points_[j], sub(points_[k], points_[j]), f);
  out.t = unit(add(frames_[j].t, sub(frames_[k].t, frames_[j].t), f));
  out.n = orthogonal(out.t, add(frames_[j].n, sub(frames_[k].n, frames_[j].n), f));
  out.b = cross(out.t, out.n);
  return out;
}

Image render_straightened_cpr(const Volume<float>& volume, const CprPath& path, const CprOptions& o) {
  check(o);
  const int w = std::max(1, static_cast<int>(std::lround(2 * o.half_width_mm / o.pixel_mm)));
  const int h = std::max(1, static_cast<int>(std::floor(path.length_mm() / o.pixel_mm)) + 1);
  Image out(w, h);
  for (int i = 0; i < h; ++i) {
    const CprPath::Frame f = path.frame_at(i * o.pixel_mm);
    for (int j = 0; j < w; ++j) out.set(j, i, shade(volume, o, add(f.p, f.n, (j + 0.5) * o.pixel_mm - o.half_width_mm)));
  }
  return out;
}

Image render_cross_section(const Volume<float>& volume, const CprPath& path, double arc_mm, const CprOptions& o) {
  check(o);
  const int w = std::max(1, static_cast<int>(std::lround(2 * o.half_width_mm / o.pixel_mm)));
  const CprPath::Frame f = path.frame_at(arc_mm);
  Image out(w, w);
  for (int i = 0; i < w; ++i) {
    const double along_b = o.half_width_mm - (i + 0.5) * o.pixel_mm;
    for (int j = 0; j < w; ++j)
      out.set(j, i, shade(volume, o, add(add(f.p, f.n, (j + 0.5) * o.pixel_mm - o.half_width_mm), f.b, along_b)));
  }
  return out;
}

}  // namespace stenomap::render
