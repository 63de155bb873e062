#pragma once
// Separable Gaussian smoothing of a volume with sigma in mm (sigma / spacing voxels per
// axis), kernels truncated at 3 sigma and normalised, edges replicated. Deterministic
// whatever the thread count. The phantoms' PSF blur and the detectors' smoothing.
#include <array>
#include <vector>

#include "framework/volume/volume.h"

namespace stenomap {

// Normalised samples of a Gaussian of sigma voxels over +-ceil(3 sigma) ({1} below 1e-6).
std::vector<float> gaussian_kernel(double sigma_voxels);

// Convolves with the three per-axis kernels (a kernel of one tap skips its axis),
// ping-ponging between v and one scratch volume; v ends up holding the result.
void separable_convolve(Volume<float>& v, const std::array<std::vector<float>, 3>& kernels);

// In place; sigma_mm <= 0 leaves v as it is.
void gaussian_blur(Volume<float>& v, double sigma_mm);

}  // namespace stenomap
