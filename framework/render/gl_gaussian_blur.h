#pragma once
// gaussian_blur (framework/volume/gaussian_blur.h) in OpenGL 4.5 compute shaders: the
// same normalised kernels truncated at 3 sigma, the same axis order (x, y, z) and edge
// replication, in z-slabs with a halo of the z kernel's radius sized to `gpu_bytes`
// (0: 512 MB), so a volume larger than GPU memory is smoothed slab by slab. Equal to
// the CPU's to float rounding (tests/framework/render/test_gl_gaussian_blur.cpp).
#include <cstdint>

#include "framework/volume/volume.h"

namespace stenomap::render {

// In place; sigma_mm <= 0 leaves v as it is. A runtime error (kGlUnavailable) without GL.
void gl_gaussian_blur(Volume<float>& v, double sigma_mm, int64_t gpu_bytes = 0);

}  // namespace stenomap::render
