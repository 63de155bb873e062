#pragma once
// The lumen in the cross-section orthogonal to the centreline, at every point of a
// branch (docs/lumen-profile.md).
//
// A disc of radius r_local + disc_margin_mm (r_local: the 75th percentile of the
// centreline radius over +-4 mm) is sampled every sample_mm by trilinear interpolation,
// and a ring of ring_mm outside it. Per point:
//   ring level B_k = median of the ring, and of each of its 8 angular sectors;
//   core level = median within r_local / 2.
// Per branch, along the arc, so that a lesion does not lower its own levels:
//   B(s) = median of B_k over +-3 mm (and so per sector);
//   L(s) = 75th percentile of the core levels over +-6 mm (the lumen level);
//   C(s) = L + calcium_factor (L - B) (the calcium threshold).
// The lumen area is partial-volume aware:
//   A = sum over the disc of clamp((I - B_q) / (L - B_q), -0.5, 1) * sample_mm^2,
// with B_q the background of the sample's sector (a myocardium on one side of the
// vessel, fat on the other), capped at B + 0.4 (L - B) (a chamber or another vessel in
// the ring) or B alone without sector_background. The noise of f is zero-mean below
// the upper clip, so A is unbiased where a [0, 1] clip is not (lumen-profile findings).
// Excluded (counted as 0):
//   - samples whose cross-section smoothed by smooth_mm (2-D Gaussian) is at or above
//     L + bright_factor (L - B): brighter than this lumen's blood is calcium, its
//     blooming, or another bright structure;
//   - a bright region that holds calcium (a raw sample >= C; smoothing lowers a thin
//     calcification's peak) and everything within calcium_rim_mm of it, the blurred
//     tail; its area is the calcium area.
#include <vector>

#include "framework/volume/volume.h"
#include "methods/lumen/centreline_tree.h"

namespace stenomap {

struct CrossSectionParams {
  double disc_margin_mm = 0, ring_mm = 0, sample_mm = 0;
  double calcium_factor = 0, calcium_rim_mm = 0, bright_factor = 0, smooth_mm = 0;
  bool sector_background = true;
};

struct CrossSection {
  double area_mm2 = 0;          // lumen area
  double calcium_mm2 = 0;       // samples at or above C
  double excluded_mm2 = 0;      // calcium and its rim: neither lumen nor non-calcified plaque
  double lumen_hu = 0, background_hu = 0, calcium_hu = 0;
  double centre_hu = 0;         // the core level at this point
  double disc_radius_mm = 0;
};

std::vector<CrossSection> measure_cross_sections(const Volume<float>& ct, const Branch& branch,
                                                 const CrossSectionParams& p);

// Trilinear sample at a physical point (continuous index clamped to the grid).
float sample_trilinear(const Volume<float>& v, const std::array<double, 3>& point_mm);

// A robust statistic of `values` over the points within +-half_window_mm of each
// point's arc; `q` in [0, 1] is the quantile (0.5: running median).
std::vector<double> running_quantile(const std::vector<double>& values, const std::vector<double>& arc_mm,
                                     double half_window_mm, double q, const std::vector<uint8_t>* use = nullptr);

}  // namespace stenomap
