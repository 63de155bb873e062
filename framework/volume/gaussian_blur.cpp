#include "framework/volume/gaussian_blur.h"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace stenomap {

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

// dst[i] = sum_j k[j] src[i + j - r] along `axis`, edges replicated. Rows (x) go through
// a padded copy; along y and z whole rows or slices are combined, so every inner loop
// runs over contiguous memory.
namespace {

void convolve_axis(const Volume<float>& src, Volume<float>& dst, int axis, const std::vector<float>& kernel) {
  const int64_t nx = src.nx(), ny = src.ny(), nz = src.nz(), r = static_cast<int64_t>(kernel.size() / 2);
  // out = k[0] in_0 + k[1] in_1 + ...: the first tap assigns, the others add.
  auto combine = [&](float* out, const float* in, int64_t n, int64_t j) {
    if (j == 0)
      for (int64_t i = 0; i < n; ++i) out[i] = kernel[0] * in[i];
    else
      for (int64_t i = 0; i < n; ++i) out[i] += kernel[j] * in[i];
  };
  tbb::parallel_for(int64_t{0}, nz, [&](int64_t z) {
    float* slice = dst.data() + z * nx * ny;
    if (axis == 0) {
      std::vector<float> line(nx + 2 * r);
      for (int64_t y = 0; y < ny; ++y) {
        const float* row = src.data() + (z * ny + y) * nx;
        for (int64_t i = 0; i < nx + 2 * r; ++i) line[i] = row[std::clamp(i - r, int64_t{0}, nx - 1)];
        for (int64_t j = 0; j <= 2 * r; ++j) combine(slice + y * nx, line.data() + j, nx, j);
      }
    } else if (axis == 1) {
      for (int64_t y = 0; y < ny; ++y)
        for (int64_t j = 0; j <= 2 * r; ++j)
          combine(slice + y * nx, src.data() + (z * ny + std::clamp(y + j - r, int64_t{0}, ny - 1)) * nx, nx, j);
    } else {
      for (int64_t j = 0; j <= 2 * r; ++j)
        combine(slice, src.data() + std::clamp(z + j - r, int64_t{0}, nz - 1) * nx * ny, nx * ny, j);
    }
  });
}

}  // namespace

void separable_convolve(Volume<float>& v, const std::array<std::vector<float>, 3>& kernels) {
  Volume<float> scratch;
  for (int axis = 0; axis < 3; ++axis) {
    if (kernels[axis].size() == 1) continue;
    if (scratch.empty()) {  // every voxel is written before it is read: no fill
      std::shared_ptr<float[]> buffer(new float[v.voxels()]);
      scratch = Volume<float>::view(v.geometry(), buffer.get(), buffer);
    }
    convolve_axis(v, scratch, axis, kernels[axis]);
    std::swap(v, scratch);
  }
}

void gaussian_blur(Volume<float>& v, double sigma_mm) {
  if (sigma_mm <= 0) return;
  std::array<std::vector<float>, 3> kernels;
  for (int axis = 0; axis < 3; ++axis) kernels[axis] = gaussian_kernel(sigma_mm / v.geometry().spacing[axis]);
  separable_convolve(v, kernels);
}

}  // namespace stenomap
