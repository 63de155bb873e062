#include "methods/lumen/lesions.h"

#include <algorithm>
#include <cmath>

#include "methods/lumen/arc_deconvolution.h"

namespace stenomap {
namespace {

// Gaussian smoothing along the arc over the `use` points only (others keep their value).
std::vector<double> gaussian_smooth(const std::vector<double>& v, const std::vector<double>& arc, double sigma,
                                    const std::vector<uint8_t>& use) {
  if (sigma <= 0) return v;
  std::vector<double> out(v);
  for (size_t k = 0; k < v.size(); ++k) {
    if (!use[k]) continue;
    double acc = 0, ws = 0;
    for (size_t j = 0; j < v.size(); ++j) {
      const double d = arc[j] - arc[k];
      if (!use[j] || std::abs(d) > 3 * sigma) continue;
      const double w = std::exp(-0.5 * d * d / (sigma * sigma));
      acc += w * v[j];
      ws += w;
    }
    out[k] = acc / ws;
  }
  return out;
}

// Local linear fit of d over the `use` points within +-half of each point; where too
// few, the previous estimate stays.
std::vector<double> local_linear(const std::vector<double>& d, const std::vector<double>& arc,
                                 const std::vector<uint8_t>& use, double half, const std::vector<double>& prev) {
  std::vector<double> out(prev);
  for (size_t k = 0; k < d.size(); ++k) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, lo = half, hi = -half;
    for (size_t j = 0; j < d.size(); ++j) {
      if (!use[j]) continue;
      const double x = arc[j] - arc[k];
      if (std::abs(x) > half) continue;
      n += 1, sx += x, sy += d[j], sxx += x * x, sxy += x * d[j];
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    if (n < 4) continue;
    const double det = n * sxx - sx * sx;
    // The fit at x = 0, not extrapolated beyond its points: a point with healthy points
    // on one side only (a lesion at a branch's end) takes the fit's value at the nearest.
    const double at = std::clamp(0.0, lo, hi);
    out[k] = det > 1e-9 * n * n ? (sxx * sy - sx * sxy + at * (n * sxy - sx * sy)) / det : sy / n;
    if (!(out[k] > 0)) out[k] = prev[k];
  }
  return out;
}

}  // namespace

std::vector<uint8_t> junction_zone(const Branch& b, const std::vector<CrossSection>& sections, double margin_mm) {
  const size_t n = std::min(b.points.size(), sections.size());
  std::vector<uint8_t> zone(b.points.size(), 0);
  for (size_t k = 0; k < n; ++k) {
    if (!(sections[k].masked_share > 0)) continue;
    const double at = b.points[k].arc_mm;
    for (size_t j = k; j-- > 0 && at - b.points[j].arc_mm <= margin_mm;) zone[j] = 1;
    for (size_t j = k; j < b.points.size() && b.points[j].arc_mm - at <= margin_mm; ++j) zone[j] = 1;
  }
  return zone;
}

BranchProfile branch_profile(const Branch& b, std::vector<CrossSection> sections, double excluded_start_mm,
                             const std::vector<uint8_t>& junction, const LesionParams& p, double psf_sigma_mm) {
  BranchProfile pr;
  const size_t n = b.points.size();
  pr.sections = std::move(sections);
  std::vector<double> arc(n);
  pr.diameter_mm.resize(n);
  pr.measurable.assign(n, 1);
  const double total = b.length_mm();
  for (size_t k = 0; k < n; ++k) {
    arc[k] = b.points[k].arc_mm;
    const bool in_parent = arc[k] < excluded_start_mm;
    const bool at_start = arc[k] < p.end_margin_mm;
    const bool at_end = arc[k] > total - p.end_margin_mm;
    const bool masked = pr.sections[k].masked_share > p.max_masked_share;
    const bool corner = k < junction.size() && junction[k] == kCornerPoint;
    if (in_parent || at_start || at_end || masked || corner) pr.measurable[k] = 0;
  }
  std::vector<double> area(n);
  for (size_t k = 0; k < n; ++k) area[k] = pr.sections[k].area_mm2;
  const double step = n > 1 ? (arc[n - 1] - arc[0]) / double(n - 1) : 0.0;
  // A section holding calcium ends its rays at edges, not by integrating the blur: it is
  // not a blurred area and keeps its measured value.
  std::vector<uint8_t> blurred(n);
  for (size_t k = 0; k < n; ++k) blurred[k] = pr.measurable[k] && !pr.sections[k].holds_calcium;
  const std::vector<double> deblurred = deconvolve_arc_profile(area, blurred, step, psf_sigma_mm, p.deblur_iterations);
  for (size_t k = 0; k < n; ++k)
    if (blurred[k]) area[k] = deblurred[k];
  for (size_t k = 0; k < n; ++k) pr.diameter_mm[k] = 2.0 * std::sqrt(std::max(area[k], 0.0) / M_PI);
  // The reference is fitted away from junctions (`junction`), where a neighbour's lumen
  // and its blur reach the cross-section.
  std::vector<uint8_t> fit(n);
  for (size_t k = 0; k < n; ++k) fit[k] = pr.measurable[k] && !(k < junction.size() && junction[k]);
  std::vector<double> ref = running_quantile(pr.diameter_mm, arc, p.reference_window_mm, 0.75, &fit);
  for (int it = 0; it < 3; ++it) {
    std::vector<uint8_t> healthy(n, 0);
    for (size_t k = 0; k < n; ++k)
      healthy[k] = fit[k] && pr.diameter_mm[k] >= (1.0 - p.healthy_drop) * ref[k];
    ref = local_linear(pr.diameter_mm, arc, healthy, p.reference_window_mm, ref);
  }
  pr.reference_mm = ref;
  pr.lumen_area_mm2.resize(n);
  std::vector<double> g(n, 0.0), ga(n, 0.0);
  for (size_t k = 0; k < n; ++k) {
    const double a_ref = M_PI * 0.25 * ref[k] * ref[k];
    const double a = area[k];
    pr.lumen_area_mm2[k] = a;
    if (ref[k] <= 0) continue;
    g[k] = 1.0 - pr.diameter_mm[k] / ref[k];
    ga[k] = 1.0 - a / a_ref;
  }
  g = gaussian_smooth(g, arc, p.degree_smooth_mm, pr.measurable);
  ga = gaussian_smooth(ga, arc, p.degree_smooth_mm, pr.measurable);
  pr.degree.resize(n);
  pr.area_degree.resize(n);
  for (size_t k = 0; k < n; ++k) {
    pr.degree[k] = pr.measurable[k] ? std::clamp(g[k], 0.0, 1.0) : 0.0;
    pr.area_degree[k] = pr.measurable[k] ? std::clamp(ga[k], 0.0, 1.0) : 0.0;
  }
  return pr;
}

double psf_sigma_from_sections(const std::vector<std::vector<CrossSection>>& sections, double min_contrast_hu) {
  std::vector<double> w;
  for (const auto& branch : sections)
    for (const CrossSection& cs : branch)
      if (cs.edge_width_mm > 0 && cs.centre_hu - cs.background_hu >= min_contrast_hu) w.push_back(cs.edge_width_mm);
  if (w.size() < kMinPsfSections) return 0.0;
  std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
  return psf_sigma_from_edge_width(w[w.size() / 2]);
}

namespace {

// Diffuse lesions and bridged occlusions reach 10 mm (issue 13's phantoms, max_gap_mm): a
// low-contrast run at most this long may be a stenosis's narrow lumen, not tissue.
constexpr double kLongestLesionMm = 10.0;
// A path from tissue into a vessel crosses its wall: sections within this of the
// crossing cut the wall obliquely.
constexpr double kWallCrossingMm = 2.0;
// Inside a branch a lesion's low contrast reaches beyond it by the blur: a run through
// tissue there must be longer than this.
constexpr double kLongestInnerRunMm = kLongestLesionMm + 2 * kWallCrossingMm;

}  // namespace

std::vector<double> local_contrast(const Branch& b, const BranchProfile& pr) {
  const size_t n = std::min(b.points.size(), pr.sections.size());
  std::vector<double> contrast(n), arc(n);
  for (size_t k = 0; k < n; ++k)
    contrast[k] = pr.sections[k].centre_hu - pr.sections[k].background_hu, arc[k] = b.points[k].arc_mm;
  return running_quantile(contrast, arc, 1.0, 0.5);
}

void trim_tissue_ends(const Branch& b, BranchProfile& pr, double min_contrast_hu) {
  const std::vector<double> local = local_contrast(b, pr);
  const size_t n = local.size();
  if (n == 0) return;
  std::vector<double> arc(n);
  for (size_t k = 0; k < n; ++k) arc[k] = b.points[k].arc_mm;
  auto drop = [&](size_t k) { pr.measurable[k] = 0, pr.degree[k] = pr.area_degree[k] = 0; };
  size_t last = n;  // the last point that is vessel
  for (size_t k = n; k-- > 0;)
    if (local[k] >= min_contrast_hu) {
      last = k;
      break;
    }
  for (size_t k = last == n ? 0 : last + 1; k < n; ++k) drop(k);
  // Before it, a run without vessel contrast longer than the longest lesion (at the
  // branch's start) or kLongestInnerRunMm (inside) is tissue that the branch passes
  // through (a root traced in from a low-contrast scan's myocardium, bridged to the
  // vessel), not a stenosis: a side branch's start inside its parent's lumen and an
  // ostial stenosis's narrow start are shorter. Neither it nor the kWallCrossingMm
  // beside it, where the path crosses the vessel's wall obliquely, is measured.
  for (size_t k = 0; last < n && k < last;) {
    if (local[k] >= min_contrast_hu) {
      ++k;
      continue;
    }
    size_t e = k;
    while (e + 1 < last && local[e + 1] < min_contrast_hu) ++e;
    if (arc[e] - arc[k] > (k == 0 ? kLongestLesionMm : kLongestInnerRunMm)) {
      const double lo = k > 0 ? arc[k] - kWallCrossingMm : arc[k], hi = arc[e] + kWallCrossingMm;
      for (size_t j = 0; j < n; ++j)
        if (arc[j] >= lo && arc[j] <= hi) drop(j);
    }
    k = e + 1;
  }
}

std::vector<Lesion> find_lesions(const Branch& b, const BranchProfile& pr, const LesionParams& p) {
  const size_t n = b.points.size();
  std::vector<Lesion> out;
  // The healthy scatter of the degree (robust: 1.4826 MAD of 1 - d/d_ref).
  std::vector<double> dev;
  for (size_t k = 0; k < n; ++k)
    if (pr.measurable[k] && pr.reference_mm[k] > 0 && pr.degree[k] < p.run_threshold)
      dev.push_back(std::abs(1.0 - pr.diameter_mm[k] / pr.reference_mm[k]));
  double sigma = 0.05;
  if (dev.size() >= 8) {
    std::nth_element(dev.begin(), dev.begin() + dev.size() / 2, dev.end());
    sigma = std::max(0.02, 1.4826 * dev[dev.size() / 2]);
  }
  // Runs of g >= run_threshold, merged over short gaps.
  std::vector<std::pair<size_t, size_t>> runs;
  for (size_t k = 0; k < n; ++k) {
    if (pr.degree[k] < p.run_threshold) continue;
    size_t e = k;
    while (e + 1 < n && pr.degree[e + 1] >= p.run_threshold) ++e;
    if (!runs.empty() && b.points[k].arc_mm - b.points[runs.back().second].arc_mm < p.merge_gap_mm)
      runs.back().second = e;
    else
      runs.push_back({k, e});
    k = e;
  }
  for (const auto& [s, e] : runs) {
    bool vessel_after = pr.ends_at_wide;
    for (size_t k = e + 1; k < n && !vessel_after; ++k)
      vessel_after = pr.measurable[k] && pr.degree[k] < p.run_threshold;
    if (!vessel_after) continue;
    size_t c = s;
    for (size_t k = s; k <= e; ++k)
      if (pr.degree[k] > pr.degree[c]) c = k;
    if (pr.degree[c] < p.min_degree) continue;
    Lesion l;
    l.branch = b.id;
    l.first = s, l.last = e, l.centre = c;
    l.start_mm = b.points[s].position_mm, l.end_mm = b.points[e].position_mm, l.centre_mm = b.points[c].position_mm;
    l.start_arc_mm = b.points[s].arc_mm, l.end_arc_mm = b.points[e].arc_mm, l.centre_arc_mm = b.points[c].arc_mm;
    l.length_mm = l.end_arc_mm - l.start_arc_mm;
    l.degree = pr.degree[c];
    l.area_degree = pr.area_degree[c];
    l.reference_diameter_mm = pr.reference_mm[c];
    l.mld_mm = (1.0 - l.degree) * l.reference_diameter_mm;
    l.mla_mm2 = pr.lumen_area_mm2[c];
    // Plaque: calcium area over the plaque area (reference lumen minus lumen).
    double calcium = 0, plaque = 0;
    for (size_t k = s; k <= e; ++k) {
      calcium = std::max(calcium, pr.sections[k].calcium_mm2);
      plaque = std::max(plaque, M_PI * 0.25 * pr.reference_mm[k] * pr.reference_mm[k] - pr.lumen_area_mm2[k]);
    }
    l.calcium_fraction = plaque > 0 ? std::min(1.0, calcium / plaque) : (calcium > 0 ? 1.0 : 0.0);
    // The calcium region of a blurred image is about half the true one (three_stenoses,
    // calcified: 0.36 measured for 0.73): the classes are cut at 0.3 and 0.05.
    l.plaque = l.calcium_fraction >= 0.3 ? "calcified" : l.calcium_fraction >= 0.05 ? "mixed" : "noncalcified";
    l.significant = l.degree >= p.significant_degree;
    l.confidence = 0.5 * std::erfc(-(l.degree - p.significant_degree) / (sigma * std::sqrt(2.0)));
    out.push_back(l);
  }
  return out;
}

}  // namespace stenomap
