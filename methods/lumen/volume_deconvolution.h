#pragma once
// A region of the CT, deblurred in 3D (docs/lumen-profile.md, "calcium sections").
//
// A calcified stenosis is blurred across the vessel and along it: its narrowest section
// is filled from its wider neighbours as well as from the calcium beside it (a 4 mm
// cosine-shaped 50 % stenosis of a 4.6 mm vessel, its area profile blurred along the
// axis by a 0.4 mm Gaussian, holds 4.99 mm^2 at its throat for 4.15: 2.52 mm for 2.3).
// A plane image deblurred in 2D undoes only the blur across the vessel. The region's voxels v are (to the extent the PSF is Gaussian)
// the true CT blurred by G_s, per axis a Gaussian of sigma
//   s_a = sqrt(s^2 - h_a^2 / 6),  at least s / 2,
// where s is the scan's PSF sigma measured on trilinearly interpolated rays and h_a the
// spacing along axis a (linear interpolation between samples h apart adds a variance of
// h^2 / 6: the voxels themselves hold less blur than the rays show).
// Richardson-Lucy undoes it on the shifted voxels y = v - floor (> 0, flux-preserving):
//   x_{i+1} = x_i . (G * (y / (G * x_i))),   x_0 = y,
// over `iterations` steps; the result is x + floor. Borders are replicated, so the
// flux sum(x - floor) = sum(y - floor) holds away from them; the caller's region reaches
// far enough beyond the part it samples (cross_section.cpp: 5 s) that they do not matter
// there.
#include <array>
#include <cstdint>

#include "framework/volume/volume.h"

namespace stenomap {

// The voxels [lo, hi] (inclusive, clamped into the grid) as a volume of their own, in the
// same physical frame.
Volume<float> crop_region(const Volume<float>& v, std::array<int64_t, 3> lo, std::array<int64_t, 3> hi);

// The per-axis sigma (mm) of the voxels' own blur for a PSF sigma measured on rays.
std::array<double, 3> voxel_psf_sigma_mm(double ray_sigma_mm, const std::array<double, 3>& spacing_mm);

// Richardson-Lucy with the per-axis Gaussian of sigma_mm (voxel_psf_sigma_mm), on v - floor_hu.
Volume<float> deconvolve_region(const Volume<float>& blurred, const std::array<double, 3>& sigma_mm, int iterations,
                                double floor_hu);

}  // namespace stenomap
