#include "methods/lumen/volume_deconvolution.h"

#include <algorithm>
#include <cmath>

#include "framework/volume/gaussian_blur.h"

namespace stenomap {

Volume<float> crop_region(const Volume<float>& v, std::array<int64_t, 3> lo, std::array<int64_t, 3> hi) {
  Geometry g = v.geometry();
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::clamp<int64_t>(lo[a], 0, g.size[a] - 1);
    hi[a] = std::clamp<int64_t>(hi[a], lo[a], g.size[a] - 1);
  }
  g.origin = v.geometry().to_physical({double(lo[0]), double(lo[1]), double(lo[2])});
  for (int a = 0; a < 3; ++a) g.size[a] = hi[a] - lo[a] + 1;
  Volume<float> out(g);
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y) {
      const float* src = &v(lo[0], lo[1] + y, lo[2] + z);
      std::copy(src, src + g.size[0], &out(0, y, z));
    }
  return out;
}

std::array<double, 3> voxel_psf_sigma_mm(double ray_sigma_mm, const std::array<double, 3>& spacing_mm) {
  std::array<double, 3> s{};
  for (int a = 0; a < 3; ++a) {
    const double v = ray_sigma_mm * ray_sigma_mm - spacing_mm[a] * spacing_mm[a] / 6.0;
    s[a] = std::max(std::sqrt(std::max(v, 0.0)), 0.5 * ray_sigma_mm);
  }
  return s;
}

Volume<float> deconvolve_region(const Volume<float>& blurred, const std::array<double, 3>& sigma_mm, int iterations,
                                double floor_hu) {
  if (iterations <= 0 || blurred.empty()) return blurred.clone();
  std::array<std::vector<float>, 3> kernels;
  for (int a = 0; a < 3; ++a) kernels[a] = gaussian_kernel(sigma_mm[a] / blurred.geometry().spacing[a]);
  constexpr float kTiny = 1e-6f;
  const size_t n = blurred.voxels();
  Volume<float> y(blurred.geometry()), x(blurred.geometry()), ratio(blurred.geometry());
  for (size_t q = 0; q < n; ++q) y[q] = std::max(static_cast<float>(blurred[q] - floor_hu), kTiny);
  std::copy(y.begin(), y.end(), x.begin());
  for (int it = 0; it < iterations; ++it) {
    std::copy(x.begin(), x.end(), ratio.begin());
    separable_convolve(ratio, kernels);                                          // G * x
    for (size_t q = 0; q < n; ++q) ratio[q] = y[q] / std::max(ratio[q], kTiny);  // y / (G * x)
    separable_convolve(ratio, kernels);                                          // G * (y / G * x)
    for (size_t q = 0; q < n; ++q) x[q] *= ratio[q];
  }
  for (size_t q = 0; q < n; ++q) x[q] = static_cast<float>(x[q] + floor_hu);
  return x;
}

}  // namespace stenomap
