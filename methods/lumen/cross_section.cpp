#include "methods/lumen/cross_section.h"

#include <algorithm>
#include <cmath>

#include "methods/lumen/intensity_model.h"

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
constexpr double kMaxSectorRise = 0.4;  // of the lumen - background contrast

// The cross-section grid at a centreline point: (2m+1)^2 samples every h mm over
// [-radius, radius]^2, raw and smoothed by a 2-D Gaussian of smooth_mm.
struct SampledDisc {
  int side = 0, m = 0;
  double h = 0;
  std::vector<double> raw, smooth;
  size_t at(int i, int j) const { return static_cast<size_t>(j) * side + i; }
  double radius(int i, int j) const { return h * std::hypot(i - m, j - m); }
  int sector(int i, int j) const {  // of kSectors equal angles
    const double a = std::atan2(double(j - m), double(i - m));
    return std::clamp(static_cast<int>((a + M_PI) / (2 * M_PI) * kSectors), 0, kSectors - 1);
  }
};

}  // namespace

float sample_trilinear(const Volume<float>& v, const std::array<double, 3>& point_mm) {
  const auto c = v.geometry().to_index(point_mm);
  int64_t i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double n = static_cast<double>(v.geometry().size[a]);
    const double x = std::clamp(c[a], 0.0, n - 1);
    i0[a] = std::min<int64_t>(static_cast<int64_t>(x), v.geometry().size[a] - 2 < 0 ? 0 : v.geometry().size[a] - 2);
    f[a] = x - i0[a];
  }
  auto at = [&](int dx, int dy, int dz) {
    const int64_t x = std::min(i0[0] + dx, v.nx() - 1), y = std::min(i0[1] + dy, v.ny() - 1),
                  z = std::min(i0[2] + dz, v.nz() - 1);
    return double(v(x, y, z));
  };
  const double c00 = at(0, 0, 0) + f[0] * (at(1, 0, 0) - at(0, 0, 0));
  const double c10 = at(0, 1, 0) + f[0] * (at(1, 1, 0) - at(0, 1, 0));
  const double c01 = at(0, 0, 1) + f[0] * (at(1, 0, 1) - at(0, 0, 1));
  const double c11 = at(0, 1, 1) + f[0] * (at(1, 1, 1) - at(0, 1, 1));
  const double c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
  return static_cast<float>(c0 + f[2] * (c1 - c0));
}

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

namespace {

SampledDisc sample_disc(const Volume<float>& ct, const CentrelinePoint& cp, double radius, double h, double smooth_mm) {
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
      g.raw[g.at(i, j)] = sample_trilinear(ct, x);
    }
  g.smooth = g.raw;
  const double sigma = smooth_mm / h;
  if (sigma > 1e-6) {
    const int r = static_cast<int>(std::ceil(3 * sigma));
    std::vector<double> k(2 * r + 1);
    double sum = 0;
    for (int t = -r; t <= r; ++t) sum += k[t + r] = std::exp(-0.5 * t * t / (sigma * sigma));
    for (double& v : k) v /= sum;
    std::vector<double> tmp(g.raw.size());
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<double>& src = pass == 0 ? g.raw : tmp;
      std::vector<double>& dst = pass == 0 ? tmp : g.smooth;
      for (int j = 0; j < g.side; ++j)
        for (int i = 0; i < g.side; ++i) {
          double acc = 0;
          for (int t = -r; t <= r; ++t) {
            const int ii = pass == 0 ? std::clamp(i + t, 0, g.side - 1) : i;
            const int jj = pass == 0 ? j : std::clamp(j + t, 0, g.side - 1);
            acc += k[t + r] * src[g.at(ii, jj)];
          }
          dst[g.at(i, j)] = acc;
        }
    }
  }
  return g;
}

}  // namespace

std::vector<CrossSection> measure_cross_sections(const Volume<float>& ct, const Branch& branch,
                                                 const CrossSectionParams& p) {
  const size_t n = branch.points.size();
  std::vector<double> arc(n), radius(n);
  for (size_t k = 0; k < n; ++k) arc[k] = branch.points[k].arc_mm, radius[k] = branch.points[k].radius_mm;
  const std::vector<double> r_local = running_quantile(radius, arc, 4.0, 0.75);

  // Pass 1: ring and core levels per point.
  std::vector<double> ring(n), core(n);
  std::vector<std::vector<double>> sector_ring(kSectors, std::vector<double>(n));
  std::vector<double> outer, inner;
  std::vector<std::vector<double>> sector_outer(kSectors);
  for (size_t k = 0; k < n; ++k) {
    const double r = std::max(r_local[k], 0.5);
    const double R = r + p.disc_margin_mm, rc = 0.5 * r;
    const SampledDisc g = sample_disc(ct, branch.points[k], R + p.ring_mm, p.sample_mm, 0.0);  // raw samples only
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
    for (int q = 0; q < kSectors; ++q) sector_ring[q][k] = sector_outer[q].empty() ? ring[k] : quantile(sector_outer[q], 0.5);
    core[k] = quantile(inner, 0.5);
  }
  const std::vector<double> B = running_quantile(ring, arc, 3.0, 0.5);
  std::vector<std::vector<double>> Bq(kSectors);
  for (int q = 0; q < kSectors; ++q) Bq[q] = running_quantile(sector_ring[q], arc, 3.0, 0.5);
  const std::vector<double> L = running_quantile(core, arc, 6.0, 0.75);

  // Pass 2: the area.
  std::vector<CrossSection> out(n);
  const double h2 = p.sample_mm * p.sample_mm, rim2 = p.calcium_rim_mm * p.calcium_rim_mm;
  for (size_t k = 0; k < n; ++k) {
    const double R = std::max(r_local[k], 0.5) + p.disc_margin_mm;
    CrossSection& cs = out[k];
    cs.lumen_hu = L[k];
    cs.background_hu = B[k];
    cs.centre_hu = core[k];
    cs.disc_radius_mm = R;
    const double contrast = std::max(L[k] - B[k], 1.0);
    cs.calcium_hu = calcium_threshold(B[k], L[k], p.calcium_factor);
    // Brighter than blood (smoothed, several noise sigmas above L): calcium, its
    // blooming, or another bright structure.
    const double bright_hu = std::min(cs.calcium_hu, L[k] + p.bright_factor * contrast);
    const SampledDisc g = sample_disc(ct, branch.points[k], R, p.sample_mm, p.smooth_mm);
    // Bright samples (calcium or blooming) and everything within calcium_rim_mm of one
    // are excluded: painted as discs on the grid. A bright region counts only when it
    // holds calcium (>= C): blood brighter than this lumen (a parent vessel, a chamber)
    // is not calcium.
    std::vector<uint8_t> excluded(g.raw.size(), 0), bright(g.raw.size(), 0);
    for (int j = 0; j < g.side; ++j)
      for (int i = 0; i < g.side; ++i) {
        if (g.radius(i, j) > R) continue;
        const double v = g.smooth[g.at(i, j)];
        // Calcium seeds on the raw samples (smoothing lowers a thin calcification's peak).
        bright[g.at(i, j)] = v >= bright_hu ? (g.raw[g.at(i, j)] >= cs.calcium_hu ? 2 : 1) : 0;
        if (bright[g.at(i, j)]) excluded[g.at(i, j)] = 1;  // brighter than blood is not this lumen
      }
    const int rim = static_cast<int>(std::floor(p.calcium_rim_mm / p.sample_mm));
    std::vector<int> stack, region;
    for (size_t start = 0; start < bright.size(); ++start) {
      if (bright[start] != 2) continue;  // a calcium seed not yet in a region
      stack.assign(1, static_cast<int>(start));
      region.clear();
      bright[start] = 3;
      while (!stack.empty()) {
        const int at = stack.back();
        stack.pop_back();
        region.push_back(at);
        const int i = at % g.side, j = at / g.side;
        const int nbr[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
        for (const auto& q : nbr) {
          if (q[0] < 0 || q[1] < 0 || q[0] >= g.side || q[1] >= g.side) continue;
          const size_t w = g.at(q[0], q[1]);
          if (bright[w] == 1 || bright[w] == 2) {
            bright[w] = 3;
            stack.push_back(static_cast<int>(w));
          }
        }
      }
      cs.calcium_mm2 += region.size() * h2;
      for (int at : region) {
        const int i = at % g.side, j = at / g.side;
        for (int dj = -rim; dj <= rim; ++dj)
          for (int di = -rim; di <= rim; ++di) {
            const int ii = i + di, jj = j + dj;
            if (ii < 0 || jj < 0 || ii >= g.side || jj >= g.side) continue;
            if ((di * di + dj * dj) * h2 <= rim2) excluded[g.at(ii, jj)] = 1;
          }
      }
    }
    double area = 0;
    for (int j = 0; j < g.side; ++j)
      for (int i = 0; i < g.side; ++i) {
        if (g.radius(i, j) > R) continue;
        const size_t at = g.at(i, j);
        if (excluded[at]) {
          cs.excluded_mm2 += h2;
          continue;
        }
        // The background of the sample's sector: myocardium on one side is not lumen.
        // A sector whose ring is brighter than soft tissue (a chamber, another vessel)
        // has no usable background there: it takes the level of soft tissue at most.
        const double b = p.sector_background ? std::min(Bq[g.sector(i, j)][k], B[k] + kMaxSectorRise * contrast) : B[k];
        area += std::clamp((g.raw[at] - b) / std::max(L[k] - b, 1.0), -0.5, 1.0) * h2;
      }
    cs.area_mm2 = std::max(area, 0.0);
  }
  return out;
}

}  // namespace stenomap
