// Our Hessian eigenvalues against ITK's (HessianRecursiveGaussianImageFilter +
// SymmetricEigenAnalysisImageFilter, methods/hessian/itk_reference.h) on the same
// volume: a peer test, so the reference `stenomap bench hessian` times is also right.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "methods/hessian/hessian_eigen.h"
#include "methods/hessian/itk_reference.h"

using namespace stenomap;

TEST_CASE("eigenvalues agree with ITK's recursive-Gaussian Hessian on a curved tube, anisotropic spacing",
          "[hessian][peer]") {
  // A Gaussian tube of width 1.2 mm along a gentle arc, 0.4 x 0.4 x 0.5 mm voxels.
  Geometry g;
  g.size = {48, 48, 40};
  g.spacing = {0.4, 0.4, 0.5};
  Volume<float> v(g);
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const double px = (x - 23.5) * 0.4, py = (y - 23.5) * 0.4, pz = (z - 19.5) * 0.5;
        const double cx = 0.02 * pz * pz, r2 = (px - cx) * (px - cx) + py * py;
        v(x, y, z) = static_cast<float>(400.0 * std::exp(-0.5 * r2 / (1.2 * 1.2)));
      }
  const double sigma = 1.0;
  HessianOptions o;
  o.sigma_mm = sigma;
  o.window = 2 * static_cast<int>(std::ceil(4 * sigma / 0.4)) + 1;  // +-4 sigma: truncation plays no part
  const EigenFields ours = compute_eigen_fields(v, o);
  const EigenFields itk = itk_eigen_fields(v, sigma, 2);
  // Away from the border (the two filters extend it differently), every eigenvalue.
  float peak = 0, worst = 0;
  for (int64_t z = 10; z < g.size[2] - 10; ++z)
    for (int64_t y = 12; y < g.size[1] - 12; ++y)
      for (int64_t x = 12; x < g.size[0] - 12; ++x) {
        const size_t i = v.index(x, y, z);
        const float a[3] = {ours.l1[i], ours.l2[i], ours.l3[i]}, b[3] = {itk.l1[i], itk.l2[i], itk.l3[i]};
        for (int k = 0; k < 3; ++k) {
          peak = std::max(peak, std::abs(a[k]));
          worst = std::max(worst, std::abs(a[k] - b[k]));
        }
      }
  INFO("largest difference " << worst << " at a peak |l| of " << peak);
  REQUIRE(peak > 10.f);
  CHECK(worst <= 0.01f * peak);  // measured 0.47 %: ITK's recursive filter approximates the Gaussian
}
