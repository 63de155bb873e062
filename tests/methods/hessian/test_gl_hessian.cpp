// The GL compute engine (llvmpipe here, a GPU where there is one) against the CPU
// engine: same eigen fields within float rounding, in every slab layout, with the
// gradient and the active mask.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <thread>

#include "methods/hessian/hessian_eigen.h"

using namespace stenomap;

namespace {

// Two crossing tubes (one bright, one with a narrowing), a calcium-like blob and
// correlated noise, HU-like values, on an anisotropic grid.
Volume<float> scene(std::array<int64_t, 3> size, std::array<double, 3> spacing, uint64_t seed) {
  Geometry g;
  g.size = size;
  g.spacing = spacing;
  Volume<float> v(g, 0.f);
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> n(0.f, 30.f);
  for (size_t i = 0; i < v.voxels(); ++i) v[i] = n(rng);
  Volume<float> s = v.like<float>(0.f);
  for (int64_t z = 0; z < size[2]; ++z)
    for (int64_t y = 0; y < size[1]; ++y)
      for (int64_t x = 0; x < size[0]; ++x) {
        const double px = x * spacing[0], py = y * spacing[1], pz = z * spacing[2];
        const double cy = size[1] * spacing[1] / 2, cz = size[2] * spacing[2] / 2;
        const double r1 = std::hypot(py - cy, pz - cz);
        const double radius = 1.6 - 0.9 * std::exp(-std::pow(px - 6.0, 2) / 2.0);
        const double r2 = std::hypot(px - 8.0, pz - cz - 0.3 * (py - cy));
        double hu = -50 + 420 / (1 + std::exp((r1 - radius) / 0.25)) + 300 / (1 + std::exp((r2 - 1.2) / 0.25));
        if (std::hypot(px - 4.0, py - cy - 1.8, pz - cz) < 0.7) hu = 900;
        // cheap correlation: average the white noise with its x and y neighbours
        const float nx = v(std::max<int64_t>(0, x - 1), y, z), ny = v(x, std::max<int64_t>(0, y - 1), z);
        s(x, y, z) = static_cast<float>(hu) + (v(x, y, z) + nx + ny) / 3.f;
      }
  return s;
}

// Max over voxels of |gl - cpu| / (|l1| + |l2| + |l3| of the CPU voxel + floor), floor a
// millionth of the field's largest eigenvalue magnitude (where every eigenvalue is ~0).
double worst_relative(const EigenFields& cpu, const EigenFields& gl) {
  double peak = 0;
  for (size_t i = 0; i < cpu.l1.voxels(); ++i)
    peak = std::max({peak, double(std::abs(cpu.l1[i])), double(std::abs(cpu.l3[i]))});
  double worst = 0;
  for (size_t i = 0; i < cpu.l1.voxels(); ++i) {
    const double scale = std::abs(cpu.l1[i]) + std::abs(cpu.l2[i]) + std::abs(cpu.l3[i]) + 1e-6 * peak;
    worst = std::max({worst, std::abs(gl.l1[i] - cpu.l1[i]) / scale, std::abs(gl.l2[i] - cpu.l2[i]) / scale,
                      std::abs(gl.l3[i] - cpu.l3[i]) / scale});
  }
  return worst;
}

}  // namespace

TEST_CASE("the GL engine's eigenvalues equal the CPU engine's within 1e-4 relative", "[hessian][gl]") {
  const Volume<float> v = scene({40, 36, 30}, {0.35, 0.35, 0.45}, 3);
  for (double sigma : {0.44, 0.875}) {
    for (int window : {9, 13}) {
      for (int64_t gpu_bytes : {int64_t(0), int64_t(2) << 20}) {  // one slab; slabs of a few slices
        INFO("sigma " << sigma << " window " << window << " gpu_bytes " << gpu_bytes);
        HessianOptions o;
        o.sigma_mm = sigma;
        o.window = window;
        o.intensity_scale = 1.0 / 4096;
        o.gradient = true;
        const EigenFields cpu = compute_eigen_fields(v, o);
        o.backend = ComputeBackend::Gl;
        o.gpu_bytes = gpu_bytes;
        const EigenFields gl = compute_eigen_fields(v, o);
        CHECK(worst_relative(cpu, gl) < 1e-4);
        double g_err = 0, g_peak = 0;
        for (size_t i = 0; i < v.voxels(); ++i)
          g_err = std::max(g_err, double(std::abs(gl.g[i] - cpu.g[i]))), g_peak = std::max(g_peak, double(cpu.g[i]));
        CHECK(g_err < 1e-4 * g_peak);
      }
    }
  }
}

TEST_CASE("the GL engine honours the active mask and the slab contract", "[hessian][gl]") {
  const Volume<float> v = scene({32, 30, 24}, {0.4, 0.4, 0.5}, 5);
  Volume<uint8_t> active = v.like<uint8_t>(0);
  for (int64_t z = 5; z < 15; ++z)
    for (int64_t x = 3; x < 20; ++x) active(x, 12, z) = 1;
  HessianOptions o;
  o.sigma_mm = 0.6;
  o.window = 11;
  o.intensity_scale = 1.0 / 4096;
  o.active = active.data();
  const EigenFields cpu = compute_eigen_fields(v, o);
  o.backend = ComputeBackend::Gl;
  o.gpu_bytes = int64_t(1) << 20;
  int64_t covered = 0, last = 0;
  bool ordered = true;
  const EigenFields gl = [&] {
    EigenFields f{v.like<float>(0.f), v.like<float>(0.f), v.like<float>(0.f), {}};
    const size_t slice = static_cast<size_t>(v.nx() * v.ny());
    for_each_eigen_slab(v.geometry(), slices_of(v), o, [&](const EigenSlab& s) {
      ordered &= s.z0 == last;
      last = s.z1;
      covered += s.z1 - s.z0;
      std::copy(s.l1, s.l1 + (s.z1 - s.z0) * slice, f.l1.data() + s.z0 * slice);
      std::copy(s.l2, s.l2 + (s.z1 - s.z0) * slice, f.l2.data() + s.z0 * slice);
      std::copy(s.l3, s.l3 + (s.z1 - s.z0) * slice, f.l3.data() + s.z0 * slice);
    });
    return f;
  }();
  CHECK(ordered);
  CHECK(covered == v.nz());
  CHECK(worst_relative(cpu, gl) < 1e-4);
  for (size_t i = 0; i < v.voxels(); ++i)
    if (cpu.l1[i] == 0.f && cpu.l2[i] == 0.f && cpu.l3[i] == 0.f) CHECK((gl.l1[i] == 0.f && gl.l3[i] == 0.f));
}

TEST_CASE("the GL engine refuses what the CPU engine refuses", "[hessian][gl]") {
  const Volume<float> v = scene({12, 12, 12}, {0.5, 0.5, 0.5}, 1);
  HessianOptions o;
  o.backend = ComputeBackend::Gl;
  o.window = 8;
  CHECK_THROWS_WITH(compute_eigen_fields(v, o), Catch::Contains("odd"));
  o.window = 9;
  o.gpu_bytes = 1000;  // not even one slice with its halo
  CHECK_THROWS_WITH(compute_eigen_fields(v, o), Catch::Contains("GPU budget"));
  CHECK(compute_backend_from("gl") == ComputeBackend::Gl);
  CHECK_THROWS_WITH(compute_backend_from("cuda"), Catch::Contains("expected cpu, gl or auto"));
}

TEST_CASE("the GL engine serves several threads, one at a time, each getting its own fields", "[hessian][gl]") {
  // The shared context is current on one thread at a time and let go after each call:
  // without that, a second thread's eglMakeCurrent fails (EGL_BAD_ACCESS).
  const Volume<float> a = scene({24, 20, 16}, {0.4, 0.4, 0.5}, 7), b = scene({24, 20, 16}, {0.4, 0.4, 0.5}, 8);
  HessianOptions o;
  o.sigma_mm = 0.6;
  o.window = 9;
  o.intensity_scale = 1.0 / 4096;
  const EigenFields cpu_a = compute_eigen_fields(a, o), cpu_b = compute_eigen_fields(b, o);
  o.backend = ComputeBackend::Gl;
  std::vector<EigenFields> out(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back([&, t] { out[t] = compute_eigen_fields(t % 2 ? b : a, o); });
  for (auto& t : threads) t.join();
  for (int t = 0; t < 4; ++t) CHECK(worst_relative(t % 2 ? cpu_b : cpu_a, out[t]) < 1e-4);
}
