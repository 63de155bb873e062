#include <catch2/catch.hpp>

#include "methods/hessian/gaussian_kernels.h"

using namespace stenomap;

TEST_CASE("truncated kernels are corrected to exact moments on their window", "[hessian][kernels]") {
  for (double sigma : {0.8, 1.25, 2.5, 3.75}) {
    for (int window : {5, 9, 13}) {
      INFO("sigma " << sigma << " window " << window);
      auto k0 = gaussian_kernel(sigma, window, 0), k1 = gaussian_kernel(sigma, window, 1), k2 = gaussian_kernel(sigma, window, 2);
      double s0 = 0, s1 = 0, m1 = 0, s2 = 0, m2 = 0;
      for (int t = -k0.radius; t <= k0.radius; ++t) {
        s0 += k0[t];
        s1 += k1[t];
        m1 += t * k1[t];
        s2 += k2[t];
        m2 += 0.5 * t * t * k2[t];
      }
      CHECK(s0 == Approx(1).margin(1e-6));   // unit gain on a constant
      CHECK(s1 == Approx(0).margin(1e-6));   // no response to a constant
      CHECK(m1 == Approx(1).margin(1e-5));   // exact slope on a ramp
      CHECK(s2 == Approx(0).margin(1e-6));   // no response to a constant
      CHECK(m2 == Approx(1).margin(1e-5));   // unit gain on t^2/2
    }
  }
}

TEST_CASE("a wide window reproduces the untruncated Gaussian derivatives", "[hessian][kernels]") {
  const double sigma = 1.5;
  auto k2 = gaussian_kernel(sigma, 31, 2);
  for (int t : {0, 1, 3}) {
    double g = std::exp(-0.5 * t * t / (sigma * sigma)) / (std::sqrt(2 * M_PI) * sigma);
    double d2 = (t * t / (sigma * sigma) - 1) / (sigma * sigma) * g;
    CHECK(k2[t] == Approx(d2).margin(1e-5));
  }
}
