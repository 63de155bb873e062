#include <catch2/catch.hpp>

#include <cmath>

#include "methods/hessian/hessian_eigen.h"

using namespace stenomap;

namespace {

// A volume whose intensity depends on the physical position only.
template <class F>
Volume<float> field(std::array<int64_t, 3> size, std::array<double, 3> spacing, F f) {
  Geometry g;
  g.size = size;
  g.spacing = spacing;
  Volume<float> v(g);
  for (int64_t z = 0; z < size[2]; ++z)
    for (int64_t y = 0; y < size[1]; ++y)
      for (int64_t x = 0; x < size[0]; ++x)
        v(x, y, z) = static_cast<float>(f((x - (size[0] - 1) / 2.0) * spacing[0], (y - (size[1] - 1) / 2.0) * spacing[1],
                                          (z - (size[2] - 1) / 2.0) * spacing[2]));
  return v;
}

size_t centre(const Volume<float>& v) { return v.index(v.nx() / 2, v.ny() / 2, v.nz() / 2); }

}  // namespace

TEST_CASE("a Gaussian profile of width s filtered at sigma = s gives Hxx = -2^(-3/2) with sigma^2 normalisation",
          "[hessian][analytic]") {
  for (double spacing : {1.0, 0.5, 0.35}) {
    for (int axis = 0; axis < 3; ++axis) {
      const double s = 1.5;  // mm
      INFO("spacing " << spacing << " axis " << axis);
      std::array<int64_t, 3> size{9, 9, 9};
      size[axis] = 2 * static_cast<int64_t>(std::ceil(6 * s / spacing)) + 1;
      auto v = field(size, {spacing, spacing, spacing}, [&](double x, double y, double z) {
        double c[3] = {x, y, z};
        return std::exp(-c[axis] * c[axis] / (2 * s * s));
      });
      HessianOptions o;
      o.sigma_mm = s;
      o.window = 2 * static_cast<int>(std::ceil(5 * s / spacing)) + 1;
      auto f = compute_eigen_fields(v, o);
      const size_t c = centre(v);
      CHECK(f.l3[c] == Approx(-std::pow(2.0, -1.5)).margin(1e-3));
      CHECK(f.l1[c] == Approx(0).margin(1e-4));
      CHECK(f.l2[c] == Approx(0).margin(1e-4));
    }
  }
}

TEST_CASE("scale normalisation makes a Gaussian tube's response independent of its width", "[hessian][invariant]") {
  // A 2-D Gaussian cross-section of width s smoothed at sigma = s: sigma^2 Hyy = -1/4 at the axis.
  for (double s : {0.7, 1.4}) {
    INFO("s " << s);
    const double sp = 0.35;
    const int64_t n = 2 * static_cast<int64_t>(std::ceil(5 * s / sp)) + 1;
    auto v = field({9, n, n}, {sp, sp, sp}, [&](double, double y, double z) { return std::exp(-(y * y + z * z) / (2 * s * s)); });
    HessianOptions o;
    o.sigma_mm = s;
    o.window = 2 * static_cast<int>(std::ceil(4 * s / sp)) + 1;
    auto f = compute_eigen_fields(v, o);
    const size_t c = centre(v);
    CHECK(f.l2[c] == Approx(-0.25).margin(2e-3));
    CHECK(f.l3[c] == Approx(-0.25).margin(2e-3));
    CHECK(f.l1[c] == Approx(0).margin(1e-4));
  }
}

// With a window of +-4 sigma the cube-shaped kernel support is close to isotropic. (At
// the dissertation's +-2 sigma windows a diagonal tube reads ~5 % weaker than an
// axis-aligned one: truncation is not rotation invariant.)
TEST_CASE("a tube gives the same eigenvalues along x, y, z and a diagonal", "[hessian][invariant]") {
  const double r = 1.0;
  auto tube = [&](auto dist2) {
    return field({41, 41, 41}, {0.25, 0.25, 0.25}, [&](double x, double y, double z) { return std::exp(-dist2(x, y, z) / (2 * r * r)); });
  };
  HessianOptions o;
  o.sigma_mm = 0.75;
  o.window = 25;
  std::vector<Volume<float>> tubes{
      tube([](double, double y, double z) { return y * y + z * z; }),
      tube([](double x, double, double z) { return x * x + z * z; }),
      tube([](double x, double y, double) { return x * x + y * y; }),
      tube([](double x, double y, double z) {  // along (1,1,1)/sqrt(3)
        double t = (x + y + z) / 3.0;
        return (x - t) * (x - t) + (y - t) * (y - t) + (z - t) * (z - t);
      })};
  auto ref = compute_eigen_fields(tubes[0], o);
  const size_t c = centre(tubes[0]);
  for (size_t i = 1; i < tubes.size(); ++i) {
    INFO("tube " << i);
    auto f = compute_eigen_fields(tubes[i], o);
    const double tol = (i < 3 ? 1e-5 : 0.01) * std::abs(ref.l3[c]);
    CHECK(f.l1[c] == Approx(ref.l1[c]).margin(tol));
    CHECK(f.l2[c] == Approx(ref.l2[c]).margin(tol));
    CHECK(f.l3[c] == Approx(ref.l3[c]).margin(tol));
  }
  CHECK(ref.l3[c] < 0);
  CHECK(ref.l2[c] == Approx(ref.l3[c]).epsilon(1e-4));
}

TEST_CASE("anisotropic spacing is honoured: the same physical tube gives the same eigenvalues", "[hessian][invariant]") {
  auto tube = [](std::array<double, 3> sp, std::array<int64_t, 3> n) {
    return field(n, sp, [](double, double y, double z) { return std::exp(-(y * y + z * z) / 2.0); });
  };
  HessianOptions o;
  o.sigma_mm = 1.0;
  o.window = 41;
  auto iso = compute_eigen_fields(tube({0.25, 0.25, 0.25}, {9, 61, 61}), o);
  auto aniso = compute_eigen_fields(tube({0.25, 0.25, 0.4}, {9, 61, 39}), o);
  CHECK(aniso.l2[aniso.l2.index(4, 30, 19)] == Approx(iso.l2[iso.l2.index(4, 30, 30)]).epsilon(2e-3));
  CHECK(aniso.l3[aniso.l3.index(4, 30, 19)] == Approx(iso.l3[iso.l3.index(4, 30, 30)]).epsilon(2e-3));
}

TEST_CASE("zeros in give zeros out, constants give zero, and negation mirrors the eigenvalues", "[hessian][invariant]") {
  auto blob = field({21, 23, 25}, {0.5, 0.5, 0.6}, [](double x, double y, double z) {
    return 100.0 * std::exp(-(x * x + 2 * y * y + 0.5 * z * z) / 4.0) + 30.0 * x;
  });
  HessianOptions o;
  o.sigma_mm = 1.0;
  o.window = 9;
  o.gradient = true;
  auto zero = compute_eigen_fields(blob.like<float>(0.f), o);
  auto flat = compute_eigen_fields(blob.like<float>(250.f), o);
  for (size_t i = 0; i < blob.voxels(); ++i) {
    REQUIRE(zero.l1[i] == 0.f);
    REQUIRE(std::abs(flat.l1[i]) + std::abs(flat.l3[i]) + flat.g[i] < 1e-3f);
  }
  Volume<float> neg = blob.clone();
  for (float& x : neg) x = -x;
  auto a = compute_eigen_fields(blob, o), b = compute_eigen_fields(neg, o);
  for (size_t i = 0; i < blob.voxels(); i += 7) {
    REQUIRE(b.l1[i] == Approx(-a.l3[i]).margin(1e-4));
    REQUIRE(b.l3[i] == Approx(-a.l1[i]).margin(1e-4));
  }
}

TEST_CASE("slab size does not change the result", "[hessian][invariant]") {
  auto v = field({17, 19, 23}, {0.4, 0.4, 0.5}, [](double x, double y, double z) {
    return std::sin(x) * std::cos(0.7 * y) + 0.3 * z * z;
  });
  HessianOptions o;
  o.sigma_mm = 0.8;
  o.window = 7;
  o.gradient = true;
  o.slab = 23;
  auto whole = compute_eigen_fields(v, o);
  for (int64_t slab : {1, 2, 5}) {
    o.slab = slab;
    auto f = compute_eigen_fields(v, o);
    for (size_t i = 0; i < v.voxels(); ++i) {
      REQUIRE(f.l1[i] == whole.l1[i]);
      REQUIRE(f.l3[i] == whole.l3[i]);
      REQUIRE(f.g[i] == whole.g[i]);
    }
  }
}

TEST_CASE("the eigenvalue gradient is |grad l1| by central differences per voxel", "[hessian]") {
  // I = x^2 y / 2 has l1 >= ... with Hxx = y, Hxy = x: not trivial; use I = a x^3/6 instead:
  // Hxx = a x, others 0 -> for a < 0 and x > 0, l3 = a x, l1 = 0; for a > 0, x > 0: l1 = a x, slope a per mm.
  const double a = 0.01;
  auto v = field({31, 9, 9}, {0.5, 0.5, 0.5}, [&](double x, double, double) { return a * x * x * x / 6.0 + 100.0; });
  HessianOptions o;
  o.sigma_mm = 0.7;
  o.window = 7;
  o.scale_normalized = false;
  o.gradient = true;
  auto f = compute_eigen_fields(v, o);
  const size_t i = v.index(22, 4, 4);  // x = +3.5 mm
  CHECK(f.l1[i] == Approx(a * 3.5).epsilon(1e-3));
  CHECK(f.g[i] == Approx(a * 0.5).epsilon(5e-3));  // per voxel: a * spacing
}

TEST_CASE("an active mask gives exact eigenvalues from each row's first to last active voxel and zeros elsewhere", "[hessian]") {
  auto v = field({15, 13, 17}, {0.4, 0.4, 0.5}, [](double x, double y, double z) { return std::cos(x) * std::exp(-0.1 * y * y) + z; });
  HessianOptions o;
  o.sigma_mm = 0.7;
  o.window = 7;
  auto full = compute_eigen_fields(v, o);
  Volume<uint8_t> mask = v.like<uint8_t>(0);
  mask(3, 4, 5) = 1;
  mask(7, 4, 5) = 1;  // row (4, 5): x 3..7
  mask(10, 12, 16) = 1;
  o.active = mask.data();
  auto part = compute_eigen_fields(v, o);
  for (int64_t z = 0; z < v.nz(); ++z)
    for (int64_t y = 0; y < v.ny(); ++y)
      for (int64_t x = 0; x < v.nx(); ++x) {
        const bool row = (y == 4 && z == 5 && x >= 3 && x <= 7) || (y == 12 && z == 16 && x == 10);
        const size_t i = v.index(x, y, z);
        REQUIRE(part.l1[i] == (row ? full.l1[i] : 0.f));
        REQUIRE(part.l3[i] == (row ? full.l3[i] : 0.f));
      }
}
