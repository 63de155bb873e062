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

// Convolves every line along `axis` with the kernel.
void convolve_axis(Volume<float>& v, int axis, const std::vector<float>& kernel) {
  if (kernel.size() == 1) return;
  const int64_t n[3] = {v.nx(), v.ny(), v.nz()};
  const int64_t stride[3] = {1, v.nx(), v.nx() * v.ny()};
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  const int64_t len = n[axis], radius = static_cast<int64_t>(kernel.size() / 2);
  tbb::parallel_for(int64_t{0}, n[a2], [&](int64_t j2) {
    std::vector<float> line(len);
    for (int64_t j1 = 0; j1 < n[a1]; ++j1) {
      float* base = v.data() + j1 * stride[a1] + j2 * stride[a2];
      for (int64_t i = 0; i < len; ++i) line[i] = base[i * stride[axis]];
      for (int64_t i = 0; i < len; ++i) {
        float acc = 0;
        for (int64_t k = -radius; k <= radius; ++k) acc += kernel[k + radius] * line[std::clamp(i + k, int64_t{0}, len - 1)];
        base[i * stride[axis]] = acc;
      }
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
