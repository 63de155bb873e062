#pragma once
// The scanner model applied to the ideal HU volume: Gaussian PSF blur and additive
// Gaussian noise, optionally spatially correlated. Both honour the voxel spacing and
// are deterministic for a seed whatever the thread count.
#include <cstdint>

#include "framework/volume/volume.h"

namespace stenomap::phantoms {

// Separable convolution with a Gaussian of standard deviation sigma_mm on every axis
// (sigma / spacing voxels per axis), kernel truncated at 3 sigma, edges replicated.
void gaussian_blur(Volume<float>& v, double sigma_mm);

// Adds noise n = (G_c * w) / ||G_c||_2 * noise_hu, where w is white standard normal
// noise and G_c the Gaussian of sigma correlation_mm (0: white): the result has
// standard deviation noise_hu. Slice z draws from its own generator seeded by (seed, z).
void add_noise(Volume<float>& v, double noise_hu, double correlation_mm, uint64_t seed);

}  // namespace stenomap::phantoms
