#include "methods/hessian/gaussian_kernels.h"

#include <cmath>

namespace stenomap {

GaussianKernel gaussian_kernel(double sigma, int window, int order) {
  GaussianKernel k;
  k.radius = window / 2;
  const int r = k.radius;
  std::vector<double> g(2 * r + 1);
  double g0 = 0, g2 = 0, g4 = 0;
  for (int t = -r; t <= r; ++t) {
    double v = std::exp(-0.5 * t * t / (sigma * sigma));
    g[t + r] = v;
    g0 += v;
    g2 += v * t * t;
    g4 += v * t * t * t * t;
  }
  k.taps.resize(g.size());
  for (int t = -r; t <= r; ++t) {
    double v = g[t + r];
    double out = 0;
    if (order == 0) {
      out = v / g0;
    } else if (order == 1) {
      out = t * v / g2;  // sum t * (t g / G2) = 1
    } else {
      // k = a t^2 g + b g with sum k = 0 and sum t^2/2 k = 1.
      double a = 2.0 / (g4 - g2 * g2 / g0), b = -a * g2 / g0;
      out = (a * t * t + b) * v;
    }
    k.taps[t + r] = static_cast<float>(out);
  }
  return k;
}

}  // namespace stenomap
