#include "methods/lumen/arc_deconvolution.h"

#include <algorithm>
#include <cmath>

namespace stenomap {
namespace {

// G_s * v, with the profile's end values held beyond its ends.
std::vector<double> blur(const std::vector<double>& v, const std::vector<double>& kernel) {
  const int n = static_cast<int>(v.size()), h = static_cast<int>(kernel.size()) / 2;
  std::vector<double> out(v.size(), 0.0);
  for (int k = 0; k < n; ++k) {
    double acc = 0;
    for (int j = -h; j <= h; ++j) acc += kernel[j + h] * v[std::clamp(k + j, 0, n - 1)];
    out[k] = acc;
  }
  return out;
}

}  // namespace

std::vector<double> deconvolve_arc_profile(const std::vector<double>& area_mm2, const std::vector<uint8_t>& use,
                                           double step_mm, double sigma_mm, int iterations) {
  const size_t n = area_mm2.size();
  if (n < 3 || sigma_mm <= 0 || iterations <= 0 || step_mm <= 0) return area_mm2;
  // Unmeasured points: linear between the measured neighbours, held at the ends.
  std::vector<double> a(area_mm2);
  std::vector<size_t> measured;
  for (size_t k = 0; k < n; ++k)
    if (use[k]) measured.push_back(k);
  if (measured.size() < 3) return area_mm2;
  for (size_t k = 0; k < n; ++k) {
    if (use[k]) continue;
    const auto hi = std::lower_bound(measured.begin(), measured.end(), k);
    if (hi == measured.begin()) a[k] = area_mm2[*hi];
    else if (hi == measured.end()) a[k] = area_mm2[measured.back()];
    else {
      const size_t k1 = *hi, k0 = *(hi - 1);
      const double t = double(k - k0) / double(k1 - k0);
      a[k] = (1 - t) * area_mm2[k0] + t * area_mm2[k1];
    }
  }
  // Richardson-Lucy needs a positive profile; the floor is far below any lumen.
  double peak = 0;
  for (double& v : a) peak = std::max(peak, v);
  const double floor = std::max(1e-6, 1e-4 * peak);
  for (double& v : a) v = std::max(v, floor);
  const int h = std::max(1, static_cast<int>(std::ceil(3 * sigma_mm / step_mm)));
  std::vector<double> kernel(2 * h + 1);
  double ks = 0;
  for (int j = -h; j <= h; ++j) ks += kernel[j + h] = std::exp(-0.5 * std::pow(j * step_mm / sigma_mm, 2));
  for (double& w : kernel) w /= ks;
  std::vector<double> est(a), ratio(n);
  for (int it = 0; it < iterations; ++it) {
    const std::vector<double> c = blur(est, kernel);
    for (size_t k = 0; k < n; ++k) ratio[k] = a[k] / std::max(c[k], floor);
    const std::vector<double> back = blur(ratio, kernel);
    for (size_t k = 0; k < n; ++k) est[k] = std::max(est[k] * back[k], floor);
  }
  for (size_t k = 0; k < n; ++k)
    if (!use[k]) est[k] = area_mm2[k];
  return est;
}

}  // namespace stenomap
