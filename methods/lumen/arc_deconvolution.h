#pragma once
// The along-vessel blur of the lumen-area profile, undone.
//
// For a vessel imaged with a point-spread function whose marginal along the vessel axis
// is a Gaussian of sigma s, the in-plane integral of the lumen fraction in the
// cross-section at arc t is the true area profile blurred along the arc:
//   A_measured(t) = (A * G_s)(t)
// (exact for a straight vessel and a plane integral that holds the whole blurred lumen).
// A short severe stenosis is filled from its wide neighbours: a 5 mm cosine-shaped 70 %
// stenosis at s = 0.45 mm keeps only ~88 % of its area dip, and reads ~55 %.
//
// Deconvolved by Richardson-Lucy (non-negative, flux-preserving):
//   A_{i+1} = A_i . (G_s * (A_measured / (G_s * A_i))),   A_0 = A_measured,
// over `iterations` steps, on a profile sampled every `step_mm` along the arc. Points not
// measured (use = 0) are filled by linear interpolation between their measured
// neighbours first, so that they neither pull nor push; they keep their measured value.
//
// The PSF sigma from the scan's own edges: across a straight edge blurred by G_s, the
// normalised profile falls from 0.75 to 0.25 over 2 * 0.6745 s = 1.349 s.
#include <cstdint>
#include <vector>

namespace stenomap {

std::vector<double> deconvolve_arc_profile(const std::vector<double>& area_mm2, const std::vector<uint8_t>& use,
                                           double step_mm, double sigma_mm, int iterations);

// sigma of a Gaussian edge from its 75 %-25 % width.
inline double psf_sigma_from_edge_width(double width_75_25_mm) { return width_75_25_mm / 1.3490; }

}  // namespace stenomap
