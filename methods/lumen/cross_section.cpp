#include "methods/lumen/cross_section.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "framework/volume/interpolate.h"
#include "methods/lumen/blurred_disc.h"
#include "methods/lumen/intensity_model.h"
#include "methods/lumen/section_deconvolution.h"
#include "methods/lumen/volume_deconvolution.h"

namespace stenomap {
namespace {

using Vec = std::array<double, 3>;

double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Two unit vectors orthogonal to t and to each other.
void basis(const Vec& t, Vec& u, Vec& w) {
  const Vec a = std::abs(t[0]) < 0.9 ? Vec{1, 0, 0} : Vec{0, 1, 0};
  u = {t[1] * a[2] - t[2] * a[1], t[2] * a[0] - t[0] * a[2], t[0] * a[1] - t[1] * a[0]};
  const double l = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u) c /= l;
  w = {t[1] * u[2] - t[2] * u[1], t[2] * u[0] - t[0] * u[2], t[0] * u[1] - t[1] * u[0]};
}

constexpr int kSectors = 8;
// A ray's background stays within [B - 0.5, B + 0.4] (L - B) of the ring's level.
constexpr double kMaxSectorRise = 0.4;
constexpr double kMaxSectorDrop = 0.5;
// The lumen level: the median within this of the centreline (a blurred small vessel
// falls off well before half its radius).
constexpr double kCoreRadiusMm = 0.3;
// A plaque level (plaque_hu) is a ray's background only when at least this share of
// L - B below the lumen level L.
constexpr double kMinPlaqueContrast = 0.25;
// A neighbouring lumen's blur reaches this far beyond its radius.
constexpr double kNeighbourHaloMm = 0.5;
// A sample is in a side branch (NeighbourLumen::by_nearest_axis) when it is nearer to the
// branch's centreline than to the section's axis by this: the branch's first point lies
// on the parent's axis, where the two distances tie.
constexpr double kSplitMarginMm = 0.1;

// The cross-section grid at a centreline point: (2m+1)^2 samples every h mm over
// [-radius, radius]^2 (the ring and core levels).
struct SampledDisc {
  int side = 0, m = 0;
  double h = 0;
  std::vector<double> raw;
  size_t at(int i, int j) const { return static_cast<size_t>(j) * side + i; }
  double radius(int i, int j) const { return h * std::hypot(i - m, j - m); }
  int sector(int i, int j) const {  // of kSectors equal angles
    const double a = std::atan2(double(j - m), double(i - m));
    return std::clamp(static_cast<int>((a + M_PI) / (2 * M_PI) * kSectors), 0, kSectors - 1);
  }
};

}  // namespace


std::vector<double> running_quantile(const std::vector<double>& values, const std::vector<double>& arc_mm,
                                     double half_window_mm, double q, const std::vector<uint8_t>* use) {
  const size_t n = values.size();
  std::vector<double> out(n, 0.0), window;
  size_t lo = 0, hi = 0;
  for (size_t k = 0; k < n; ++k) {
    while (lo < n && arc_mm[lo] < arc_mm[k] - half_window_mm) ++lo;
    while (hi < n && arc_mm[hi] <= arc_mm[k] + half_window_mm) ++hi;
    window.clear();
    for (size_t j = lo; j < hi; ++j)
      if (!use || (*use)[j]) window.push_back(values[j]);
    out[k] = window.empty() ? values[k] : quantile(window, q);
  }
  return out;
}

std::vector<double> local_radii(const Branch& branch) {
  const size_t n = branch.points.size();
  std::vector<double> arc(n), radius(n);
  for (size_t k = 0; k < n; ++k) arc[k] = branch.points[k].arc_mm, radius[k] = branch.points[k].radius_mm;
  std::vector<double> r = running_quantile(radius, arc, 4.0, 0.75);
  for (double& x : r) x = std::max(x, 0.5);
  return r;
}

namespace {

// `sample(x)`: the image at a patient-frame point (the CT, or a deblurred plane image).
SampledDisc sample_disc(const auto& sample, const CentrelinePoint& cp, double radius, double h) {
  SampledDisc g;
  g.h = h;
  g.m = static_cast<int>(std::ceil(radius / h));
  g.side = 2 * g.m + 1;
  Vec u, w;
  basis(cp.tangent, u, w);
  g.raw.resize(static_cast<size_t>(g.side) * g.side);
  for (int j = 0; j < g.side; ++j)
    for (int i = 0; i < g.side; ++i) {
      const double a = (i - g.m) * h, b = (j - g.m) * h;
      const Vec x{cp.position_mm[0] + a * u[0] + b * w[0], cp.position_mm[1] + a * u[1] + b * w[1],
                  cp.position_mm[2] + a * u[2] + b * w[2]};
      g.raw[g.at(i, j)] = sample(x);
    }
  return g;
}


// Rays from a centreline point in its cross-section: nr directions, m samples every h mm
// from the point; smooth = 3 x 3 box over (ray, radius), wide = 5 x 5 (the background).
struct RayFan {
  int nr = 0, m = 0;
  double h = 0;
  std::array<double, 3> u{}, w{};
  std::vector<double> raw_, smooth_, wide_;
  std::array<double, 3> position(const CentrelinePoint& cp, int j, int i) const {
    const double t = 2 * M_PI * j / nr, r = i * h, cu = r * std::cos(t), cw = r * std::sin(t);
    return {cp.position_mm[0] + cu * u[0] + cw * w[0], cp.position_mm[1] + cu * u[1] + cw * w[1],
            cp.position_mm[2] + cu * u[2] + cw * w[2]};
  }
  size_t at(int j, int i) const { return static_cast<size_t>(j) * m + i; }
  double raw(int j, int i) const { return raw_[at(j, i)]; }
  double smooth(int j, int i) const { return smooth_[at(j, i)]; }
  double wide(int j, int i) const { return wide_[at(j, i)]; }
};

std::vector<double> box(const std::vector<double>& v, int nr, int m, int half) {
  std::vector<double> out(v.size());
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < m; ++i) {
      double acc = 0;
      int count = 0;
      for (int dj = -half; dj <= half; ++dj)
        for (int di = -half; di <= half; ++di) {
          const int ii = i + di;
          if (ii < 0 || ii >= m) continue;
          acc += v[static_cast<size_t>((j + dj + nr) % nr) * m + ii];
          ++count;
        }
      out[static_cast<size_t>(j) * m + i] = acc / count;
    }
  return out;
}

RayFan sample_rays(const auto& sample, const CentrelinePoint& cp, int nr, double h, double length) {
  RayFan f;
  f.nr = nr;
  f.m = static_cast<int>(std::ceil(length / h)) + 1;
  f.h = h;
  basis(cp.tangent, f.u, f.w);
  const Vec &u = f.u, &w = f.w;
  f.raw_.resize(static_cast<size_t>(nr) * f.m);
  for (int j = 0; j < nr; ++j) {
    const double t = 2 * M_PI * j / nr, cu = std::cos(t), cw = std::sin(t);
    for (int i = 0; i < f.m; ++i) {
      const double r = i * h;
      f.raw_[f.at(j, i)] = sample(Vec{cp.position_mm[0] + r * (cu * u[0] + cw * w[0]),
                                                 cp.position_mm[1] + r * (cu * u[1] + cw * w[1]),
                                                 cp.position_mm[2] + r * (cu * u[2] + cw * w[2])});
    }
  }
  f.smooth_ = box(f.raw_, nr, f.m, 1);
  f.wide_ = box(f.raw_, nr, f.m, 2);
  return f;
}

// A ray's 75 %-25 % edge width: where its normalised profile (S - b) / (L - b) first
// falls below 0.75 and then below 0.25, walking out; -1 where the ray starts below 0.9
// (a lumen narrower than the blur) or does not fall to 0.25 before its limit.
double edge_width_75_25(const RayFan& f, int j, double b, double L, double limit) {
  const double c = std::max(L - b, 1.0);
  auto q = [&](int i) { return (f.smooth(j, i) - b) / c; };
  if (q(0) < 0.9) return -1;
  double r75 = -1;
  for (int i = 1; i < f.m && (i - 1) * f.h <= limit; ++i) {
    const double q0 = q(i - 1), q1 = q(i);
    for (double level : {0.75, 0.25}) {
      if (!(q0 >= level && q1 < level)) continue;
      const double r = f.h * (i - 1 + (q0 - level) / std::max(q0 - q1, 1e-9));
      if (level == 0.75 && r75 < 0) r75 = r;
      else if (level == 0.25 && r75 >= 0) return r - r75;
    }
  }
  return -1;
}

// Where a ray's smoothed profile first falls below `level` (interpolated, mm), walking
// out no further than sample `last`; nullopt where it starts below it (a lumen narrower
// than the blur: its partial volume is integrated out to its background instead) or
// does not fall below it by then.
std::optional<double> local_half_edge(const RayFan& f, int j, double level, int last) {
  if (f.smooth(j, 0) < level) return std::nullopt;
  for (int i = 1; i < f.m && i <= last; ++i) {
    const double s0 = f.smooth(j, i - 1), s1 = f.smooth(j, i);
    if (s1 < level) return f.h * (i - 1 + (s0 - level) / std::max(s0 - s1, 1e-9));
  }
  return std::nullopt;
}

// The neighbours' points within reach of a centreline point (their lumen can meet a ray).
// `rho_mm`: the sample's distance from the section's axis (the ray's origin).
struct NearbyLumen {
  std::vector<std::array<double, 3>> points;
  std::vector<double> radius;
  std::vector<uint8_t> by_nearest_axis;  // NeighbourLumen::by_nearest_axis
  bool inside(const std::array<double, 3>& x, double rho_mm) const {
    const double nearer = rho_mm - kSplitMarginMm;  // a side branch's point must be nearer than this
    for (size_t q = 0; q < points.size(); ++q) {
      const double dx = x[0] - points[q][0], dy = x[1] - points[q][1], dz = x[2] - points[q][2];
      const double d2 = dx * dx + dy * dy + dz * dz, r = radius[q] + kNeighbourHaloMm;
      if (d2 < r * r && (!by_nearest_axis[q] || (nearer > 0 && d2 < nearer * nearer))) return true;
    }
    return false;
  }
};

// A calcification is blurred along the vessel as well: its calcium spans at least this
// much of the arc (test9, seeds 1-3: every calcified or mixed lesion's run of calcium
// sections spans >= 1.25 mm; 7 of the 8 runs of 1-2 sections lay > 6 mm from any lesion).
constexpr double kMinCalciumRunMm = 0.75;

// A calcium run's region for the 3D deblur (volume_deconvolution.h) reaches this many of
// the rays' PSF sigmas beyond the rays: Richardson-Lucy blurs twice a step, so a border's
// replicated values travel inward beyond one kernel's 3 sigmas
// (test_volume_deconvolution.cpp: 3 sigmas inside a crop's border its deblurred values
// are up to 0.19 HU off the whole volume's, 5 sigmas inside 0.02 HU). A longer run is
// split into regions of at most kMaxRegionArcMm of arc.
constexpr double kRegionMarginSigmas = 5.0;
constexpr double kMaxRegionArcMm = 6.0;

// Richardson-Lucy's floor for a calcium section's image (it needs y - floor > 0): below
// the lowest background a ray may take (kMaxSectorDrop).
double deblur_floor_hu(const CrossSection& cs) {
  return cs.background_hu - kMaxSectorDrop * std::max(cs.lumen_hu - cs.background_hu, 1.0);
}

// The lumen's own centre in a section holding calcium (cross_section.h): on a grid of
// kOriginStepMm over the disc of radius r_loc, smoothed 3 x 3, the sample that lies
// deepest inside the blood-level band, maximising min(distance to a sample >= bright_hu,
// distance to a sample < half) (chamfer distances, 3-4 weights). Nullopt when no sample
// lies kMinOriginDepthMm deep: no lumen beside the calcium to centre on.
constexpr double kOriginStepMm = 0.1;
constexpr double kMinOriginDepthMm = 0.15;

std::optional<Vec> lumen_origin(const auto& sample, const CentrelinePoint& cp, double r_loc, double half,
                                double bright_hu) {
  const double reach = r_loc + 0.5;  // the distances need the band's surroundings
  const SampledDisc g = sample_disc(sample, cp, reach, kOriginStepMm);
  const int n = g.side;
  std::vector<double> s(g.raw.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double acc = 0;
      int count = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if (i + di >= 0 && i + di < n && j + dj >= 0 && j + dj < n) acc += g.raw[g.at(i + di, j + dj)], ++count;
      s[g.at(i, j)] = acc / count;
    }
  // Chamfer distance (in steps x 3) to the nearest sample where `outside` holds.
  auto chamfer = [&](auto outside) {
    constexpr int kFar = 1 << 28;
    std::vector<int> d(s.size());
    for (size_t q = 0; q < s.size(); ++q) d[q] = outside(s[q]) ? 0 : kFar;
    auto relax = [&](int i, int j, int di, int dj, int w) {
      const int a = i + di, b = j + dj;
      if (a < 0 || a >= n || b < 0 || b >= n) return;
      d[g.at(i, j)] = std::min(d[g.at(i, j)], d[g.at(a, b)] + w);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) relax(i, j, -1, 0, 3), relax(i, j, 0, -1, 3), relax(i, j, -1, -1, 4), relax(i, j, 1, -1, 4);
    for (int j = n - 1; j >= 0; --j)
      for (int i = n - 1; i >= 0; --i) relax(i, j, 1, 0, 3), relax(i, j, 0, 1, 3), relax(i, j, 1, 1, 4), relax(i, j, -1, 1, 4);
    return d;
  };
  const std::vector<int> to_bright = chamfer([&](double v) { return v >= bright_hu; });
  const std::vector<int> to_dark = chamfer([&](double v) { return v < half; });
  int best = 0, bi = g.m, bj = g.m;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (g.radius(i, j) > r_loc) continue;
      const int depth = std::min(to_bright[g.at(i, j)], to_dark[g.at(i, j)]);
      if (depth > best) best = depth, bi = i, bj = j;
    }
  if (best * kOriginStepMm / 3 < kMinOriginDepthMm) return std::nullopt;
  Vec u, w;
  basis(cp.tangent, u, w);
  const double a = (bi - g.m) * kOriginStepMm, b = (bj - g.m) * kOriginStepMm;
  return Vec{cp.position_mm[0] + a * u[0] + b * w[0], cp.position_mm[1] + a * u[1] + b * w[1],
             cp.position_mm[2] + a * u[2] + b * w[2]};
}

NearbyLumen nearby_lumen(const CentrelinePoint& cp, double r, const CrossSectionParams& p,
                         const std::vector<NeighbourLumen>& neighbours) {
  const double reach = r + p.disc_margin_mm + 2 * p.edge_margin_mm;
  NearbyLumen nearby;
  for (const NeighbourLumen& nb : neighbours)
    for (size_t q = 0; q < nb.points_mm.size(); ++q) {
      const auto& a = nb.points_mm[q];
      const auto& c = cp.position_mm;
      const double d = std::hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2]);
      if (d < reach + nb.radius_mm[q]) {
        nearby.points.push_back(a);
        nearby.radius.push_back(nb.radius_mm[q]);
        nearby.by_nearest_axis.push_back(nb.by_nearest_axis);
      }
    }
  return nearby;
}

// One cross-section by rays (cross_section.h): the limit of each ray, then the
// partial-volume integral of the lumen fraction up to it, without the calcium's rim.
// `sample` finds the rays' ends (the CT, or a calcium section's deblurred plane);
// `values` is integrated up to them (the CT: the partial-volume integral needs the blur
// the area is unbiased under), the same image when `one_image`.
// `psf_sigma_mm` > 0: a ray that ends at an edge ends at the half level between L and its
// own background, plus the tail of a disc blurred by the PSF beyond (cross_section.h,
// "local half edge").
void measure_rays(const auto& sample, const auto& values, bool one_image, const CentrelinePoint& centre, double r_loc,
                  const CrossSectionParams& p, const NearbyLumen& nearby, CrossSection& cs, double psf_sigma_mm = 0) {
  const int nr = std::max(8, p.rays);
  const double h = p.sample_mm, dtheta = 2 * M_PI / nr;
  const double search = r_loc + p.disc_margin_mm;  // the edge lies within
  cs.disc_radius_mm = search + p.edge_margin_mm;
  const double L = cs.lumen_hu, B = cs.background_hu, C = cs.calcium_hu;
  const double contrast = std::max(L - B, 1.0), half = 0.5 * (L + B);
  const double bright_hu = std::min(C, L + p.bright_factor * contrast);
  CentrelinePoint cp = centre;
  RayFan f = sample_rays(sample, cp, nr, h, cs.disc_radius_mm), f_values;

  // A section holds calcium when a smoothed sample within the search reaches C; then
  // anything brighter than blood (bright_hu) is calcium or its blooming, not lumen.
  bool section_calcium = false;
  for (int j = 0; j < nr && !section_calcium; ++j)
    for (int i = 0; i < f.m && i * h <= search; ++i)
      if (f.smooth(j, i) >= C) section_calcium = true;
  cs.holds_calcium = section_calcium;
  // There the rays start from the lumen's own centre: the centreline of a lumen merged
  // with its calcium into one bright blob runs through the calcium.
  if (section_calcium && p.calcium_recentre)
    if (const auto o = lumen_origin(sample, centre, r_loc, half, bright_hu)) {
      cp.position_mm = *o;
      f = sample_rays(sample, cp, nr, h, cs.disc_radius_mm);
    }
  if (!one_image) f_values = sample_rays(values, cp, nr, h, cs.disc_radius_mm);
  const RayFan& fv = one_image ? f : f_values;
  const double event_hu = section_calcium ? bright_hu : C;
  // limit: where a ray's integral ends; reach: where it ends without the local half edge
  // (its background's lowest point), within which a neighbour's lumen masks it; tail: the
  // blurred lumen's share beyond limit.
  std::vector<double> limit(nr, 0.0), reach(nr, 0.0), tail(nr, 0.0), b(nr, B), edge_width(nr, -1.0);
  std::vector<uint8_t> masked(nr, 0);
  std::vector<std::array<double, 2>> calcium;  // in-plane positions of calcium samples
  for (int j = 0; j < nr; ++j) {
    // Walking out, the first event: calcium, or the drop below the half level (the edge).
    int calcium_at = -1;
    double edge = search;
    for (int i = 0; i < f.m && i * h <= search; ++i) {
      const double v = f.smooth(j, i);
      if (v >= event_hu) {
        calcium_at = i;
        break;
      }
      if (v < half) {
        edge = i == 0 ? 0.0 : h * (i - 1 + (f.smooth(j, i - 1) - half) / std::max(f.smooth(j, i - 1) - v, 1e-9));
        break;
      }
    }
    if (calcium_at >= 0) {
      // The lumen ends at the steepest rise before the calcium's peak (a thin
      // calcification's blurred peak is low: its half level would lie inside it).
      int peak = calcium_at;
      for (int i = calcium_at; i < f.m; ++i)
        if (f.smooth(j, i) > f.smooth(j, peak)) peak = i;
      int steepest = 0;
      double rise = -std::numeric_limits<double>::infinity();
      for (int i = 0; i <= peak; ++i) {
        const double g = f.smooth(j, std::min(i + 1, f.m - 1)) - f.smooth(j, std::max(i - 1, 0));
        if (g > rise) rise = g, steepest = i;
      }
      limit[j] = reach[j] = steepest * h;
    } else {
      // The background's lowest point within edge_margin_mm beyond the edge, before a
      // neighbouring structure's blur rises: the tissue that touches the lumen (fat,
      // myocardium, or the non-calcified plaque of a stenosis).
      const int i0 = std::min(f.m - 1, static_cast<int>(std::ceil(edge / h)));
      const int i1 = std::min(f.m - 1, static_cast<int>(std::floor((edge + p.edge_margin_mm) / h)));
      int lowest = i0;
      for (int i = i0; i <= i1; ++i)
        if (f.wide(j, i) < f.wide(j, lowest)) lowest = i;
      limit[j] = reach[j] = lowest * h;
      b[j] = std::clamp(fv.wide(j, lowest), B - kMaxSectorDrop * contrast, B + kMaxSectorRise * contrast);
      edge_width[j] = edge_width_75_25(f, j, b[j], L, limit[j]);
      if (psf_sigma_mm > 0) {
        auto e = local_half_edge(f, j, 0.5 * (L + b[j]), lowest);
        // A ray that ends well inside the vessel's local radius crosses plaque: its
        // background is the plaque's level, not the fat beyond a plaque thinner than the
        // blur (cross_section.h). Only a plaque level between b and blood, well below L.
        if (e && *e < p.plaque_ray_fraction * r_loc && p.plaque_hu > b[j] && p.plaque_hu < L - kMinPlaqueContrast * contrast)
          if (const auto in_plaque = local_half_edge(f, j, 0.5 * (L + p.plaque_hu), lowest)) {
            b[j] = p.plaque_hu;
            e = in_plaque;
          }
        if (e) {
          limit[j] = *e;
          tail[j] = blurred_disc_tail_mm2(*e, psf_sigma_mm).value_or(0.0) * dtheta;
        }
      }
    }
    const double t = 2 * M_PI * j / nr;
    for (int i = 0; i < f.m; ++i)
      if (f.smooth(j, i) >= C) calcium.push_back({i * h * std::cos(t), i * h * std::sin(t)});
    // A ray that runs into a neighbouring lumen before it ends measures that lumen.
    if (!nearby.points.empty())
      for (int i = 0; i * h <= reach[j] + p.edge_margin_mm && i < f.m && !masked[j]; ++i)
        masked[j] = nearby.inside(f.position(cp, j, i), i * h);
  }

  // Calcium's blurred tail (its blooming) raises the tissue beside it towards the lumen
  // level: samples within calcium_rim_mm of calcium and darker than blood are not lumen.
  const double rim2 = p.calcium_rim_mm * p.calcium_rim_mm;
  auto in_rim = [&](int j, int i) {
    const double t = 2 * M_PI * j / nr, x = i * h * std::cos(t), y = i * h * std::sin(t);
    for (const auto& c : calcium)
      if ((c[0] - x) * (c[0] - x) + (c[1] - y) * (c[1] - y) <= rim2) return true;
    return false;
  };
  double area = 0, moment_u = 0, moment_w = 0, mass = 0;
  int kept = 0;
  for (int j = 0; j < nr; ++j) {
    if (masked[j]) continue;
    ++kept;
    const double cos_t = std::cos(2 * M_PI * j / nr), sin_t = std::sin(2 * M_PI * j / nr);
    bool holds_calcium = false;
    for (int i = 0; i < f.m; ++i) {
      const double lo = std::max(0.0, (i - 0.5) * h), hi = std::min(limit[j], (i + 0.5) * h);
      const double w = 0.5 * (std::max(hi, lo) * std::max(hi, lo) - lo * lo) * dtheta;
      if (fv.smooth(j, i) >= C) holds_calcium = true;
      if (w <= 0) continue;
      if (!calcium.empty() && fv.smooth(j, i) < L && in_rim(j, i)) continue;
      const double part = std::clamp((fv.raw(j, i) - b[j]) / std::max(L - b[j], 1.0), -0.5, 1.0) * w;
      area += part;
      if (part > 0) mass += part, moment_u += part * i * h * cos_t, moment_w += part * i * h * sin_t;
    }
    area += tail[j];
    if (holds_calcium)  // the calcium area, for the plaque class: its bright region as scanned
      for (int i = 0; i < fv.m; ++i)
        if (fv.smooth(j, i) >= bright_hu) cs.calcium_mm2 += std::max(0.125 * h, i * h) * h * dtheta;
  }
  cs.masked_share = 1.0 - double(kept) / nr;
  cs.has_centroid = kept == nr && mass > 0;
  if (cs.has_centroid)
    for (int a = 0; a < 3; ++a) cs.centroid_mm[a] = cp.position_mm[a] + (moment_u * f.u[a] + moment_w * f.w[a]) / mass;
  std::vector<double> widths;
  for (int j = 0; j < nr; ++j)
    if (!masked[j] && edge_width[j] > 0) widths.push_back(edge_width[j]);
  cs.edge_width_mm = widths.size() * 2 >= static_cast<size_t>(nr) ? quantile(widths, 0.5) : 0.0;
  const double scale = kept > 0 ? double(nr) / kept : 0.0;
  cs.area_mm2 = std::max(area, 0.0) * scale;
  cs.calcium_mm2 *= scale;
}


}  // namespace

std::vector<CrossSection> measure_cross_sections(const Volume<float>& ct, const Branch& branch,
                                                 const CrossSectionParams& p,
                                                 const std::vector<NeighbourLumen>& neighbours) {
  const size_t n = branch.points.size();
  std::vector<double> arc(n);
  for (size_t k = 0; k < n; ++k) arc[k] = branch.points[k].arc_mm;
  const std::vector<double> r_local = local_radii(branch);
  const auto on_ct = [&ct](const Vec& x) { return static_cast<double>(sample_linear(ct, x)); };

  // Pass 1: ring and core levels per point.
  std::vector<double> ring(n), core(n), noise(n), brightest(n);
  std::vector<double> outer, inner, spread;
  std::vector<std::vector<double>> sector_outer(kSectors);
  for (size_t k = 0; k < n; ++k) {
    const double r = r_local[k];
    const double R = r + p.disc_margin_mm, rc = std::min(0.5 * r, kCoreRadiusMm);
    const SampledDisc g = sample_disc(on_ct, branch.points[k], R + p.ring_mm, p.sample_mm);
    outer.clear();
    inner.clear();
    for (auto& so : sector_outer) so.clear();
    for (int j = 0; j < g.side; ++j)
      for (int i = 0; i < g.side; ++i) {
        const double d = g.radius(i, j);
        if (d >= R && d <= R + p.ring_mm) {
          outer.push_back(g.raw[g.at(i, j)]);
          sector_outer[g.sector(i, j)].push_back(g.raw[g.at(i, j)]);
        }
        if (d <= rc) inner.push_back(g.raw[g.at(i, j)]);
      }
    ring[k] = quantile(outer, 0.5);
    // The noise: 1.4826 MAD within each sector of the ring (one tissue each), the median
    // over the sectors.
    spread.clear();
    for (auto& so : sector_outer) {
      if (so.size() < 8) continue;
      const double m = quantile(so, 0.5);
      for (double& v : so) v = std::abs(v - m);
      spread.push_back(1.4826 * quantile(so, 0.5));
    }
    noise[k] = quantile(spread, 0.5);
    core[k] = quantile(inner, 0.5);
    // The disc's brightest 3 x 3 mean: does the section hold calcium?
    brightest[k] = -std::numeric_limits<double>::infinity();
    for (int j = 1; j + 1 < g.side; ++j)
      for (int i = 1; i + 1 < g.side; ++i) {
        if (g.radius(i, j) > R) continue;
        double acc = 0;
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) acc += g.raw[g.at(i + di, j + dj)];
        brightest[k] = std::max(brightest[k], acc / 9);
      }
  }
  const std::vector<double> B = running_quantile(ring, arc, 3.0, 0.5);
  const std::vector<double> sigma = running_quantile(noise, arc, 3.0, 0.5);
  std::vector<double> L = running_quantile(core, arc, 6.0, 0.75);
  // The lumen level from the sections without calcium: a calcified stenosis's blurred
  // calcium raises its core above the blood level (where every section nearby holds
  // calcium, from them all).
  if (p.lumen_level_without_calcium) {
    std::vector<uint8_t> clear(n);
    for (size_t k = 0; k < n; ++k)
      clear[k] = brightest[k] < std::max(calcium_threshold(B[k], L[k], p.calcium_factor), L[k] + p.calcium_noise_sigmas * sigma[k]);
    L = running_quantile(core, arc, 6.0, 0.75, &clear);
  }

  // Pass 2: the area, ray by ray.
  auto measure = [&](size_t k, CrossSection& cs) {
    const double r = r_local[k];
    measure_rays(on_ct, on_ct, true, branch.points[k], r, p, nearby_lumen(branch.points[k], r, p, neighbours), cs);
  };
  std::vector<CrossSection> out(n);
  for (size_t k = 0; k < n; ++k) {
    CrossSection& cs = out[k];
    cs.lumen_hu = L[k];
    cs.background_hu = B[k];
    cs.centre_hu = core[k];
    cs.noise_hu = sigma[k];
    // Calcium is brighter than blood by a share of the contrast, and by enough noise
    // sigmas that noise in the lumen is not calcium.
    cs.calcium_hu = std::max(calcium_threshold(B[k], L[k], p.calcium_factor), L[k] + p.calcium_noise_sigmas * sigma[k]);
    measure(k, cs);
  }
  // Calcium found over less than kMinCalciumRunMm of arc is the noise's brightest speck,
  // not a calcification (blurred along the vessel too): those sections are measured as
  // sections without calcium, their calcium level out of reach. A run at a branch's end
  // may be the visible part of a longer calcification and stays. The sections' spacing
  // is the branch's length over a whole number of steps, a little under or over step_mm,
  // so the length is compared with half a step of slack.
  const double step = n > 1 ? (arc[n - 1] - arc[0]) / static_cast<double>(n - 1) : 0.0;
  for (size_t k = 0; k < n;) {
    if (!out[k].holds_calcium) {
      ++k;
      continue;
    }
    size_t e = k;
    while (e + 1 < n && out[e + 1].holds_calcium) ++e;
    if (k > 0 && e + 1 < n && static_cast<double>(e - k + 1) * step < kMinCalciumRunMm - 0.5 * step)
      for (size_t q = k; q <= e; ++q) {
        CrossSection& cs = out[q];
        cs.calcium_hu = std::numeric_limits<double>::infinity();
        cs.area_mm2 = cs.calcium_mm2 = cs.edge_width_mm = cs.masked_share = 0;
        measure(q, cs);
      }
    k = e + 1;
  }
  return out;
}

void remeasure_sections(const Volume<float>& ct, const Branch& branch, const CrossSectionParams& p, double psf_sigma_mm,
                        const std::vector<NeighbourLumen>& neighbours, std::vector<CrossSection>& sections,
                        const Branch* cut) {
  if (psf_sigma_mm <= 0) return;
  const size_t n = std::min(branch.points.size(), sections.size());
  std::vector<double> arc(n);
  for (size_t k = 0; k < n; ++k) arc[k] = branch.points[k].arc_mm;
  const std::vector<double> r_local = local_radii(branch);
  // Where section k is cut: the lumen-centred point, or the branch's own.
  auto at = [&](size_t k) -> const CentrelinePoint& { return cut ? cut->points[k] : branch.points[k]; };
  const auto on_ct = [&ct](const Vec& x) { return static_cast<double>(sample_linear(ct, x)); };
  // Calcium sections deblurred in 3D: each run of them gets one region of the CT around
  // it, deblurred once (volume_deconvolution.h); region[k] is the run's for section k.
  std::vector<Volume<float>> regions;
  std::vector<int> region(n, -1);
  if (p.calcium_deblur_iterations > 0 && p.calcium_deblur_3d) {
    const Geometry& geo = ct.geometry();
    const std::array<double, 3> sigma = voxel_psf_sigma_mm(psf_sigma_mm, geo.spacing);
    for (size_t k = 0; k < n;) {
      if (!sections[k].holds_calcium) {
        ++k;
        continue;
      }
      // One region per run, or per kMaxRegionArcMm of a longer one (a long run along a
      // diagonal would make one box of millions of voxels).
      size_t e = k;
      while (e + 1 < n && sections[e + 1].holds_calcium && arc[e + 1] - arc[k] <= kMaxRegionArcMm) ++e;
      // Rays reach disc_radius_mm (and a sample) from the lumen's own centre, within
      // r_local of the centreline point; the region reaches kRegionMarginSigmas beyond.
      std::array<int64_t, 3> lo{}, hi{};
      lo.fill(std::numeric_limits<int64_t>::max());
      hi.fill(std::numeric_limits<int64_t>::min());
      double floor_hu = std::numeric_limits<double>::infinity();
      for (size_t q = k; q <= e; ++q) {
        const CrossSection& cs = sections[q];
        const double pad = r_local[q] + cs.disc_radius_mm + p.sample_mm + kRegionMarginSigmas * psf_sigma_mm;
        const std::array<double, 3> c = geo.to_index(at(q).position_mm);
        for (int a = 0; a < 3; ++a) {
          const double d = pad / geo.spacing[a] + 1;  // and the trilinear footprint
          lo[a] = std::min(lo[a], static_cast<int64_t>(std::floor(c[a] - d)));
          hi[a] = std::max(hi[a], static_cast<int64_t>(std::ceil(c[a] + d)));
        }
        floor_hu = std::min(floor_hu, deblur_floor_hu(cs));
      }
      regions.push_back(deconvolve_region(crop_region(ct, lo, hi), sigma, p.calcium_deblur_iterations, floor_hu));
      for (size_t q = k; q <= e; ++q) region[q] = static_cast<int>(regions.size()) - 1;
      k = e + 1;
    }
  }
  for (size_t k = 0; k < n; ++k) {
    CrossSection& cs = sections[k];
    const CentrelinePoint& cp = at(k);
    const double r = r_local[k];
    if (!cs.holds_calcium) {
      if (!p.local_half_edge) continue;
      // The same rays, each ending at its local half level, the PSF's tail added.
      auto half_edge_at = [&](const CentrelinePoint& x) {
        CrossSection again = cs;
        again.calcium_mm2 = 0;  // summed by measure_rays
        measure_rays(on_ct, on_ct, true, x, r, p, nearby_lumen(x, r, p, neighbours), again, psf_sigma_mm);
        return again;
      };
      CrossSection again = half_edge_at(cp);
      // A moved cut that meets calcium the first pass did not: not deblurred, so not used.
      if (again.holds_calcium && cut) again = half_edge_at(branch.points[k]);
      cs = again;
      continue;
    }
    if (p.calcium_deblur_iterations <= 0) continue;
    CrossSection again = cs;
    again.area_mm2 = again.calcium_mm2 = again.edge_width_mm = 0;
    if (region[k] >= 0) {
      const Volume<float>& sharp = regions[static_cast<size_t>(region[k])];
      const auto on_region = [&sharp](const Vec& x) { return static_cast<double>(sample_linear(sharp, x)); };
      measure_rays(on_region, on_ct, false, cp, r, p, nearby_lumen(cp, r, p, neighbours), again);
    } else {
      // The plane image over the rays' reach and 3 sigmas more, deblurred in 2D.
      SampledDisc g = sample_disc(on_ct, cp, cs.disc_radius_mm + 3 * psf_sigma_mm, p.sample_mm);
      SectionImage plane;
      plane.h = g.h, plane.m = g.m, plane.side = g.side;
      plane.centre_mm = cp.position_mm;
      basis(cp.tangent, plane.u, plane.w);  // sample_disc's axes
      plane.values = std::move(g.raw);
      const double floor_hu = deblur_floor_hu(cs);
      const SectionImage sharp = deconvolve_section(plane, psf_sigma_mm, p.calcium_deblur_iterations, floor_hu);
      const auto on_plane = [&sharp](const Vec& x) { return sharp.sample(x); };
      measure_rays(on_plane, on_ct, false, cp, r, p, nearby_lumen(cp, r, p, neighbours), again);
    }
    again.holds_calcium = true;  // the sharpened calcium may fall below C at a ray's sampling; the section is one
    cs = again;
  }
}

}  // namespace stenomap
