#pragma once
// Truncated, corrected 1-D Gaussian derivative kernels for separable filtering.
//
// A Gaussian truncated to a window of w voxels (radius r = (w-1)/2) loses mass, and a
// plain truncated second-derivative kernel then responds to flat intensity and keeps
// only part of its gain (at w = 13, sigma = 3.75 voxels: ~16 % of the true gain).
// The kernels here are corrected on the window so that, as correlation kernels
// (out[i] = sum_t k[t] * in[i + t], t = -r..r):
//   order 0: sum k = 1                            (unit gain on a constant)
//   order 1: sum k = 0, sum t k = 1               (exact on a linear ramp)
//   order 2: sum k = 0, sum t^2/2 k = 1           (zero on a constant, exact on t^2/2)
// Derivatives are in index units; the caller scales by spacing.
#include <cstddef>
#include <vector>

namespace stenomap {

struct GaussianKernel {
  int radius = 0;
  std::vector<float> taps;  // 2*radius+1 values, taps[t + radius]
  float operator[](int t) const { return taps[static_cast<size_t>(t + radius)]; }
};

// sigma in voxels (> 0), window odd >= 3 (the support w x w x w of the dissertation).
GaussianKernel gaussian_kernel(double sigma_voxels, int window, int order);

}  // namespace stenomap
