// The GL Gaussian blur against the CPU one (framework/volume/gaussian_blur.h): same
// kernels, axis order and edge replication, in one slab or many.
#include <catch2/catch.hpp>

#include <random>

#include "framework/render/gl_gaussian_blur.h"
#include "framework/volume/gaussian_blur.h"

using namespace stenomap;

TEST_CASE("the GL Gaussian blur equals the CPU's to float rounding, in any slab layout", "[render][gl]") {
  Geometry g;
  g.size = {37, 29, 23};
  g.spacing = {0.35, 0.4, 0.5};
  Volume<float> v(g);
  std::mt19937 rng(4);
  std::normal_distribution<float> n(40.f, 200.f);
  for (float& x : v) x = n(rng);
  v(0, 0, 0) = 3000.f;  // a corner spike: the replicated edges must match
  for (double sigma : {0.4, 1.1}) {
    for (int64_t budget : {int64_t(0), int64_t(250) << 10}) {  // one slab; slabs of a few slices
      INFO("sigma " << sigma << " budget " << budget);
      Volume<float> cpu = v.clone(), gl = v.clone();
      gaussian_blur(cpu, sigma);
      render::gl_gaussian_blur(gl, sigma, budget);
      double worst = 0;
      for (size_t i = 0; i < v.voxels(); ++i) worst = std::max(worst, double(std::abs(cpu[i] - gl[i])));
      CHECK(worst < 1e-3);  // HU, on values of +-1000
      double moved = 0;
      for (size_t i = 0; i < v.voxels(); ++i) moved = std::max(moved, double(std::abs(cpu[i] - v[i])));
      CHECK(moved > 10);  // it did blur
    }
  }
  Volume<float> same = v.clone();
  render::gl_gaussian_blur(same, 0);
  CHECK(same[0] == v[0]);
}
