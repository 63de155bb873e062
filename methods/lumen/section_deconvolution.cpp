#include "methods/lumen/section_deconvolution.h"

#include "framework/volume/gaussian_blur.h"

#include <algorithm>
#include <cmath>

namespace stenomap {
namespace {

// The framework's Gaussian (normalised, +-ceil(3 sigma)) in double.
std::vector<double> gaussian_taps(double sigma_px) {
  const std::vector<float> k = gaussian_kernel(sigma_px);
  return {k.begin(), k.end()};
}

// Separable correlation with a symmetric kernel, borders replicated.
void blur_in_place(std::vector<double>& v, int side, const std::vector<double>& k, std::vector<double>& tmp) {
  const int r = static_cast<int>(k.size() / 2);
  tmp.resize(v.size());
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      double acc = 0;
      for (int t = -r; t <= r; ++t) acc += k[t + r] * v[static_cast<size_t>(j) * side + std::clamp(i + t, 0, side - 1)];
      tmp[static_cast<size_t>(j) * side + i] = acc;
    }
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      double acc = 0;
      for (int t = -r; t <= r; ++t) acc += k[t + r] * tmp[static_cast<size_t>(std::clamp(j + t, 0, side - 1)) * side + i];
      v[static_cast<size_t>(j) * side + i] = acc;
    }
}

}  // namespace

double SectionImage::sample(const std::array<double, 3>& x) const {
  const double dx = x[0] - centre_mm[0], dy = x[1] - centre_mm[1], dz = x[2] - centre_mm[2];
  const double a = (dx * u[0] + dy * u[1] + dz * u[2]) / h + m, b = (dx * w[0] + dy * w[1] + dz * w[2]) / h + m;
  const double fa = std::clamp(a, 0.0, side - 1.0), fb = std::clamp(b, 0.0, side - 1.0);
  const int i0 = std::min(static_cast<int>(fa), side - 2), j0 = std::min(static_cast<int>(fb), side - 2);
  const double ta = fa - i0, tb = fb - j0;
  return (1 - tb) * ((1 - ta) * at(i0, j0) + ta * at(i0 + 1, j0)) + tb * ((1 - ta) * at(i0, j0 + 1) + ta * at(i0 + 1, j0 + 1));
}

SectionImage blur_section(const SectionImage& image, double sigma_mm) {
  SectionImage out = image;
  std::vector<double> tmp;
  if (sigma_mm > 0) blur_in_place(out.values, out.side, gaussian_taps(sigma_mm / image.h), tmp);
  return out;
}

SectionImage deconvolve_section(const SectionImage& blurred, double sigma_mm, int iterations, double floor_hu) {
  SectionImage out = blurred;
  if (sigma_mm <= 0 || iterations <= 0 || blurred.side < 2) return out;
  const std::vector<double> k = gaussian_taps(sigma_mm / blurred.h);
  constexpr double kTiny = 1e-6;
  std::vector<double> y(blurred.values.size()), x, ratio, tmp;
  for (size_t q = 0; q < y.size(); ++q) y[q] = std::max(blurred.values[q] - floor_hu, kTiny);
  x = y;
  for (int it = 0; it < iterations; ++it) {
    ratio = x;
    blur_in_place(ratio, blurred.side, k, tmp);                                       // G * x
    for (size_t q = 0; q < y.size(); ++q) ratio[q] = y[q] / std::max(ratio[q], kTiny);  // y / (G * x)
    blur_in_place(ratio, blurred.side, k, tmp);                                       // G * (y / G * x)
    for (size_t q = 0; q < y.size(); ++q) x[q] *= ratio[q];
  }
  for (size_t q = 0; q < y.size(); ++q) out.values[q] = x[q] + floor_hu;
  return out;
}

}  // namespace stenomap
