#include "phantoms/imaging.h"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "framework/volume/gaussian_blur.h"
#include "phantoms/seeds.h"

namespace stenomap::phantoms {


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
  std::array<std::vector<float>, 3> kernels;
  for (int axis = 0; axis < 3; ++axis) {
    kernels[axis] = gaussian_kernel(correlation_mm / v.geometry().spacing[axis]);
    double s = 0;
    for (float w : kernels[axis]) s += double(w) * w;
    norm2 *= s;
  }
  separable_convolve(noise, kernels);
  const float scale = static_cast<float>(noise_hu / std::sqrt(norm2));
  tbb::parallel_for(size_t{0}, v.voxels(), [&](size_t i) { v[i] += scale * noise[i]; });
}

}  // namespace stenomap::phantoms
