#include "phantoms/imaging.h"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "phantoms/seeds.h"

namespace stenomap::phantoms {

namespace {

std::vector<float> gaussian_kernel(double sigma_voxels) {
  if (sigma_voxels <= 1e-6) return {1.0f};
  const int radius = std::max(1, static_cast<int>(std::ceil(3 * sigma_voxels)));
  std::vector<double> k(2 * radius + 1);
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += k[i + radius] = std::exp(-0.5 * i * i / (sigma_voxels * sigma_voxels));
  std::vector<float> out(k.size());
  for (size_t i = 0; i < k.size(); ++i) out[i] = static_cast<float>(k[i] / sum);
  return out;
}

// out[i] = sum_j k[j] in[i + j - r] along `axis`, edges replicated. Rows (x) go through
// a padded copy; along y and z whole rows or slices are combined, so every inner loop
// runs over contiguous memory.
void convolve_axis(Volume<float>& v, int axis, const std::vector<float>& kernel) {
  if (kernel.size() == 1) return;
  const int64_t nx = v.nx(), ny = v.ny(), nz = v.nz(), r = static_cast<int64_t>(kernel.size() / 2);
  const Volume<float> src = v.clone();
  auto accumulate = [&](float* out, const float* in, int64_t n, float w) {
    for (int64_t i = 0; i < n; ++i) out[i] += w * in[i];
  };
  tbb::parallel_for(int64_t{0}, nz, [&](int64_t z) {
    float* slice = v.data() + z * nx * ny;
    if (axis == 0) {
      std::vector<float> line(nx + 2 * r);
      for (int64_t y = 0; y < ny; ++y) {
        const float* row = src.data() + (z * ny + y) * nx;
        for (int64_t i = 0; i < nx + 2 * r; ++i) line[i] = row[std::clamp(i - r, int64_t{0}, nx - 1)];
        std::fill(slice + y * nx, slice + (y + 1) * nx, 0.0f);
        for (int64_t j = 0; j <= 2 * r; ++j) accumulate(slice + y * nx, line.data() + j, nx, kernel[j]);
      }
    } else if (axis == 1) {
      std::fill(slice, slice + nx * ny, 0.0f);
      for (int64_t y = 0; y < ny; ++y)
        for (int64_t j = 0; j <= 2 * r; ++j)
          accumulate(slice + y * nx, src.data() + (z * ny + std::clamp(y + j - r, int64_t{0}, ny - 1)) * nx, nx, kernel[j]);
    } else {
      std::fill(slice, slice + nx * ny, 0.0f);
      for (int64_t j = 0; j <= 2 * r; ++j)
        accumulate(slice, src.data() + std::clamp(z + j - r, int64_t{0}, nz - 1) * nx * ny, nx * ny, kernel[j]);
    }
  });
}

}  // namespace

void gaussian_blur(Volume<float>& v, double sigma_mm) {
  if (sigma_mm <= 0) return;
  for (int axis = 0; axis < 3; ++axis) convolve_axis(v, axis, gaussian_kernel(sigma_mm / v.geometry().spacing[axis]));
}

void add_noise(Volume<float>& v, double noise_hu, double correlation_mm, uint64_t seed) {
  if (noise_hu <= 0) return;
  Volume<float> noise = v.like<float>();
  const size_t slice = static_cast<size_t>(v.nx()) * v.ny();
  tbb::parallel_for(int64_t{0}, v.nz(), [&](int64_t z) {
    std::mt19937_64 rng(mix_seed(seed, static_cast<uint64_t>(z)));
    std::normal_distribution<float> normal(0.0f, 1.0f);
    float* p = noise.data() + z * slice;
    for (size_t i = 0; i < slice; ++i) p[i] = normal(rng);
  });
  double norm2 = 1;  // squared L2 norm of the separable kernel: the product over axes
  if (correlation_mm > 0) {
    for (int axis = 0; axis < 3; ++axis) {
      auto k = gaussian_kernel(correlation_mm / v.geometry().spacing[axis]);
      double s = 0;
      for (float w : k) s += double(w) * w;
      norm2 *= s;
      convolve_axis(noise, axis, k);
    }
  }
  const float scale = static_cast<float>(noise_hu / std::sqrt(norm2));
  tbb::parallel_for(size_t{0}, v.voxels(), [&](size_t i) { v[i] += scale * noise[i]; });
}

}  // namespace stenomap::phantoms
