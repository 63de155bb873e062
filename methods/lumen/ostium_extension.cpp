#include "methods/lumen/ostium_extension.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "framework/volume/interpolate.h"
#include "methods/lumen/coronary_mask.h"
#include "methods/lumen/cross_section.h"

namespace stenomap {
namespace {

using Vec = std::array<double, 3>;

constexpr double kMaxShift = 0.6;        // per step, towards the section's bright centroid: this share of the step
constexpr double kDirectionArmMm = 2.0;  // the root's direction: its chord over this; a child within it makes the root a junction
constexpr double kMinApproach = 0.1;     // each step nearer to the wide structure by this share of it
constexpr double kCoreShare = 0.5;       // the centroid's disc: this share of the vessel's radius
constexpr double kTurn = 0.3;            // the direction's running mean: this share of the last step
constexpr double kSampleMm = 0.1;        // the cross-section's sampling step

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec add(const Vec& a, const Vec& b, double s = 1.0) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
double norm(const Vec& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Vec unit(const Vec& a) {
  const double n = norm(a);
  return n > 0 ? Vec{a[0] / n, a[1] / n, a[2] / n} : a;
}

// The image at a patient-frame point; nullopt outside the volume.
std::optional<double> value_at(const Volume<float>& v, const Vec& x) {
  const auto i = v.geometry().to_index(x);
  for (int a = 0; a < 3; ++a)
    if (i[a] < 0 || i[a] > static_cast<double>(v.geometry().size[a] - 1)) return std::nullopt;
  return sample_linear(v, x);
}

// The centroid of the samples at or above `threshold` in the disc of radius r through x
// normal to d; nullopt when none lies within r / 2 of x.
std::optional<Vec> bright_centroid(const Volume<float>& ct, const Vec& x, const Vec& d, double r, double threshold) {
  Vec u = std::abs(d[0]) < 0.9 ? Vec{1, 0, 0} : Vec{0, 1, 0};
  u = unit(add(u, d, -(u[0] * d[0] + u[1] * d[1] + u[2] * d[2])));
  const Vec w{d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]};
  const int m = static_cast<int>(std::ceil(r / kSampleMm));
  Vec sum{0, 0, 0};
  double count = 0;
  bool near = false;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j) {
      const double a = i * kSampleMm, b = j * kSampleMm;
      if (a * a + b * b > r * r) continue;
      const Vec p = add(add(x, u, a), w, b);
      const auto v = value_at(ct, p);
      if (!v || *v < threshold) continue;
      sum = add(sum, p), count += 1;
      near |= a * a + b * b <= 0.25 * r * r;
    }
  if (count == 0 || !near) return std::nullopt;
  return Vec{sum[0] / count, sum[1] / count, sum[2] / count};
}

// The path back from a root (its points, nearest the root first); empty when the root
// does not lie by a wide structure or the first step already stops.
std::vector<Vec> path_to_ostium(const Branch& br, const Volume<float>& ct, const Volume<float>& to_wide_mm,
                                double threshold_hu, double step_mm) {
  const CentrelinePoint& root = br.points.front();
  const auto root_wide = value_at(to_wide_mm, root.position_mm);
  if (!root_wide || *root_wide >= kAnchorReachMm) return {};
  size_t k = 1;
  while (k + 1 < br.points.size() && br.points[k].arc_mm < kDirectionArmMm) ++k;
  Vec d = unit(sub(root.position_mm, br.points[k].position_mm));
  // The lumen's core: half the vessel's radius by its root (the root's own radius is the
  // depth of its cut face), away from the wall where the aorta enters the disc.
  const double r = kCoreShare * local_radii(br).front();
  std::vector<Vec> path;
  Vec x = root.position_mm;
  double wide = *root_wide;
  for (double s = step_mm; s <= kMaxExtensionMm + 1e-9; s += step_mm) {
    Vec y = add(x, d, step_mm);
    const auto c = bright_centroid(ct, y, d, r, threshold_hu);
    if (!c) break;
    Vec shift = sub(*c, y);
    const double n = norm(shift), most = kMaxShift * step_mm;
    if (n > most) shift = {shift[0] * most / n, shift[1] * most / n, shift[2] * most / n};
    y = add(x, unit(sub(add(y, shift), x)), step_mm);  // a step of step_mm, turned towards the centroid
    const auto wy = value_at(to_wide_mm, y);
    const auto hu = value_at(ct, y);
    if (!wy || !hu || *wy <= -kWideMarginMm || *hu < threshold_hu || *wy > wide - kMinApproach * step_mm) break;
    d = unit(add(Vec{(1 - kTurn) * d[0], (1 - kTurn) * d[1], (1 - kTurn) * d[2]}, unit(sub(y, x)), kTurn));
    path.push_back(y);
    x = y, wide = *wy;
  }
  return path;
}

}  // namespace

std::vector<size_t> extend_roots_to_ostia(CentrelineTree& tree, const Volume<float>& ct,
                                          const Volume<float>& to_wide_mm, double threshold_hu, double step_mm,
                                          double tangent_mm) {
  std::vector<size_t> added(tree.branches.size(), 0);
  if (to_wide_mm.empty() || step_mm <= 0) return added;
  for (size_t b = 0; b < tree.branches.size(); ++b) {
    Branch& br = tree.branches[b];
    if (br.parent >= 0 || br.points.size() < 2) continue;
    // A root that is a junction (a child leaves within kDirectionArmMm of it) is not a
    // vessel's end.
    bool junction = false;
    for (const Branch& child : tree.branches)
      junction |= child.parent == static_cast<int>(b) && child.parent_point >= 0 &&
                  static_cast<size_t>(child.parent_point) < br.points.size() &&
                  br.points[static_cast<size_t>(child.parent_point)].arc_mm <= kDirectionArmMm;
    if (junction) continue;
    const std::vector<Vec> path = path_to_ostium(br, ct, to_wide_mm, threshold_hu, step_mm);
    if (path.empty()) continue;
    const size_t n = path.size();
    std::vector<CentrelinePoint> points(n);
    const double r = local_radii(br).front();
    for (size_t q = 0; q < n; ++q) {
      points[q].position_mm = path[n - 1 - q];
      points[q].radius_mm = r;  // outside the mask: the vessel's radius by the root
    }
    points.insert(points.end(), br.points.begin(), br.points.end());
    points[0].arc_mm = 0;
    for (size_t q = 1; q < points.size(); ++q)
      points[q].arc_mm = points[q - 1].arc_mm + norm(sub(points[q].position_mm, points[q - 1].position_mm));
    // Chords for the new points and those within tangent_mm of them; the tree's own
    // tangents beyond.
    chord_tangents(points, tangent_mm);
    for (size_t q = n; q < points.size(); ++q)
      if (points[q].arc_mm - points[n].arc_mm > tangent_mm) points[q].tangent = br.points[q - n].tangent;
    br.points = std::move(points);
    added[b] = n;
    for (Branch& child : tree.branches)
      if (child.parent == static_cast<int>(b)) child.parent_point += static_cast<int>(n);
  }
  return added;
}

}  // namespace stenomap
