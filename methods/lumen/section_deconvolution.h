#pragma once
// A cross-section's plane image, deblurred (docs/lumen-profile.md, "calcium sections").
//
// Near calcium a small lumen and the calcium beside it are one bright blob: at a
// 0.4 mm PSF a 0.6-1 mm lumen inside a calcium ring never reaches the blood level, and
// its edges are the calcium's. The plane image I of a section, sampled on a square grid,
// is (to the extent the structure is long against the PSF) the true section blurred by
// the in-plane PSF, a Gaussian G_s of the scan's sigma s:
//   I = (f * G_s) + noise.
// Richardson-Lucy undoes it on the shifted image y = I - floor (> 0, flux-preserving):
//   x_{i+1} = x_i . (G_s * (y / (G_s * x_i))),   x_0 = y,
// over `iterations` steps; the result is x + floor. The grid reaches 3 s beyond the
// region measured, so its replicated borders do not matter there.
#include <array>
#include <cstddef>
#include <vector>

namespace stenomap {

// A square grid of side 2m+1 samples every h mm in the plane spanned by u and w around
// `centre_mm` (patient frame).
struct SectionImage {
  int m = 0, side = 0;
  double h = 0;
  std::array<double, 3> centre_mm{}, u{}, w{};
  std::vector<double> values;  // row-major, [j * side + i]: i along u, j along w

  double& at(int i, int j) { return values[static_cast<size_t>(j) * side + i]; }
  double at(int i, int j) const { return values[static_cast<size_t>(j) * side + i]; }
  // Bilinear at a patient-frame point, projected onto the plane; borders replicated.
  double sample(const std::array<double, 3>& x_mm) const;
};

SectionImage deconvolve_section(const SectionImage& blurred, double sigma_mm, int iterations, double floor_hu);

// The grid blurred by G_s (separable, truncated at 3 s, borders replicated): the forward model.
SectionImage blur_section(const SectionImage& image, double sigma_mm);

}  // namespace stenomap
