#include "phantoms/centreline.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace stenomap::phantoms {

std::vector<Vec3> straight_line(const Vec3& from, const Vec3& to) { return resample({from, to}); }

std::vector<Vec3> helix(const Vec3& start, const Vec3& axis, double radius_mm, double pitch_mm, double turns) {
  const Vec3 a = axis.normalized();
  Vec3 u = a.unitOrthogonal(), v = a.cross(u);
  const Vec3 centre = start - radius_mm * u;
  const int n = std::max(16, static_cast<int>(std::ceil(turns * 720)));
  std::vector<Vec3> pts;
  for (int i = 0; i <= n; ++i) {
    double phi = 2 * std::numbers::pi * turns * i / n;
    pts.push_back(centre + radius_mm * (std::cos(phi) * u + std::sin(phi) * v) + pitch_mm * turns * i / n * a);
  }
  return resample(pts);
}

// Centripetal Catmull-Rom (alpha = 1/2): knots spaced by sqrt of the chord lengths
// (Barry-Goldman pyramid evaluation).
std::vector<Vec3> spline_through(const std::vector<Vec3>& points) {
  if (points.size() < 3) return resample(points);
  std::vector<Vec3> p;
  p.push_back(2 * points.front() - points[1]);
  p.insert(p.end(), points.begin(), points.end());
  p.push_back(2 * points.back() - points[points.size() - 2]);
  std::vector<Vec3> out;
  for (size_t i = 1; i + 2 < p.size(); ++i) {
    const Vec3 &p0 = p[i - 1], &p1 = p[i], &p2 = p[i + 1], &p3 = p[i + 2];
    double t0 = 0, t1 = t0 + std::sqrt((p1 - p0).norm()) + 1e-9, t2 = t1 + std::sqrt((p2 - p1).norm()) + 1e-9,
           t3 = t2 + std::sqrt((p3 - p2).norm()) + 1e-9;
    const int n = std::max(8, static_cast<int>(std::ceil((p2 - p1).norm() / 0.02)));
    for (int k = (i == 1 ? 0 : 1); k <= n; ++k) {
      double t = t1 + (t2 - t1) * k / n;
      Vec3 a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
      Vec3 a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
      Vec3 a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
      Vec3 b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
      Vec3 b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
      out.push_back((t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2);
    }
  }
  return resample(out);
}

double arc_length(const std::vector<Vec3>& polyline) {
  double len = 0;
  for (size_t i = 1; i < polyline.size(); ++i) len += (polyline[i] - polyline[i - 1]).norm();
  return len;
}

std::vector<Vec3> resample(const std::vector<Vec3>& polyline) {
  if (polyline.size() < 2) return polyline;
  const double total = arc_length(polyline);
  const int n = std::max(1, static_cast<int>(std::round(total / kCentrelineStep)));
  std::vector<Vec3> out;
  out.reserve(n + 1);
  size_t seg = 1;
  double seg_start = 0;
  for (int k = 0; k <= n; ++k) {
    double s = total * k / n;
    while (seg + 1 < polyline.size() && seg_start + (polyline[seg] - polyline[seg - 1]).norm() < s) {
      seg_start += (polyline[seg] - polyline[seg - 1]).norm();
      ++seg;
    }
    double len = (polyline[seg] - polyline[seg - 1]).norm();
    double f = len > 0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(polyline[seg - 1] + f * (polyline[seg] - polyline[seg - 1]));
  }
  return out;
}

std::vector<Frame> transport_frames(const std::vector<Vec3>& curve) {
  std::vector<Frame> frames(curve.size());
  auto tangent = [&](size_t i) {
    size_t a = i == 0 ? 0 : i - 1, b = std::min(curve.size() - 1, i + 1);
    Vec3 d = curve[b] - curve[a];
    return d.norm() > 0 ? Vec3(d.normalized()) : Vec3(0, 0, 1);
  };
  Vec3 t = tangent(0), n1 = t.unitOrthogonal();
  for (size_t i = 0; i < curve.size(); ++i) {
    Vec3 ti = tangent(i);
    // Rotate the previous normal by the rotation taking the previous tangent to this one.
    n1 = Eigen::Quaterniond::FromTwoVectors(t, ti) * n1;
    n1 = (n1 - n1.dot(ti) * ti).normalized();
    t = ti;
    frames[i] = {ti, n1, ti.cross(n1)};
  }
  return frames;
}

std::vector<Vec3> make_tortuous(const std::vector<Vec3>& curve, double amplitude_mm, double wavelength_mm,
                                std::mt19937_64& rng) {
  if (amplitude_mm <= 0 || curve.size() < 2) return curve;
  std::uniform_real_distribution<double> phase(0, 2 * std::numbers::pi), stretch(0.7, 1.4);
  struct Wave {
    double k, phase;
  };
  std::array<std::array<Wave, 3>, 2> waves;
  for (auto& dir : waves)
    for (auto& w : dir) w = {2 * std::numbers::pi / (wavelength_mm * stretch(rng)), phase(rng)};
  const auto frames = transport_frames(curve);
  std::vector<Vec3> out(curve.size());
  for (size_t i = 0; i < curve.size(); ++i) {
    double s = i * kCentrelineStep;
    double fade = std::min(1.0, s / wavelength_mm);
    fade = fade * fade * (3 - 2 * fade);
    std::array<double, 2> d{0, 0};
    for (int j = 0; j < 2; ++j)
      for (const auto& w : waves[j]) d[j] += std::sin(w.k * s + w.phase) / 3.0;
    out[i] = curve[i] + amplitude_mm * fade * (d[0] * frames[i].n1 + d[1] * frames[i].n2);
  }
  return resample(out);
}

}  // namespace stenomap::phantoms
