#pragma once
// The scanner model applied to the ideal HU volume: Gaussian PSF blur and additive
// Gaussian noise, optionally spatially correlated. Both honour the voxel spacing and
// are deterministic for a seed whatever the thread count.
#include <cstdint>

#include "framework/volume/gaussian_blur.h"  // the PSF blur: gaussian_blur
#include "framework/volume/volume.h"

namespace stenomap::phantoms {

// Adds noise n = (G_c * w) / ||G_c||_2 * noise_hu, where w is white standard normal
// noise and G_c the Gaussian of sigma correlation_mm (0: white): the result has
// standard deviation noise_hu. Slice z draws from its own generator seeded by (seed, z).
void add_noise(Volume<float>& v, double noise_hu, double correlation_mm, uint64_t seed);

}  // namespace stenomap::phantoms
