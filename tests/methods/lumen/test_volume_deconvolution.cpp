// A region of the CT deblurred in 3D (methods/lumen/volume_deconvolution.h), and the
// calcium sections measured on it (cross_section.h, pass 3).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "framework/registry/registry.h"
#include "framework/volume/gaussian_blur.h"
#include "framework/volume/interpolate.h"
#include "methods/lumen/cross_section.h"
#include "methods/lumen/lumen_profile.h"
#include "methods/lumen/volume_deconvolution.h"
#include "tests/methods/lumen/tube_scene.h"

using namespace stenomap;
using stenomap::test::axis_branch;
using stenomap::test::straight_scene;

namespace {

// A ball of radius r (400 HU) in -100 HU on a 0.3 x 0.3 x 0.4 mm grid, each voxel the
// mean of 4^3 sub-samples (its partial volume); `direction` the grid's axes.
Volume<float> ball(double r, const std::array<double, 9>& direction = {1, 0, 0, 0, 1, 0, 0, 0, 1}) {
  Geometry g;
  g.size = {31, 31, 25};
  g.spacing = {0.3, 0.3, 0.4};
  g.direction = direction;
  g.origin = {0, 0, 0};
  g.origin = g.to_physical({-15, -12, -12});  // the ball's centre at index (15, 12, 12)
  Volume<float> v(g, -100.0f);
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        int inside = 0;
        for (int c = 0; c < 4; ++c)
          for (int b = 0; b < 4; ++b)
            for (int a = 0; a < 4; ++a) {
              const auto p = g.to_physical({x + (a + 0.5) / 4 - 0.5, y + (b + 0.5) / 4 - 0.5, z + (c + 0.5) / 4 - 0.5});
              inside += std::hypot(p[0], p[1], p[2]) < r;
            }
        v(x, y, z) = static_cast<float>(-100.0 + 500.0 * inside / 64);
      }
  return v;
}

double l1_distance(const Volume<float>& a, const Volume<float>& b) {
  double d = 0;
  for (size_t q = 0; q < a.voxels(); ++q) d += std::abs(a[q] - b[q]);
  return d;
}

double flux(const Volume<float>& a, double floor_hu) {
  double f = 0;
  for (float v : a) f += v - floor_hu;
  return f;
}

double diameter(const CrossSection& cs) { return 2 * std::sqrt(cs.area_mm2 / std::numbers::pi); }

// Pass 3 on a copy of `measured` at the 0.4 mm PSF, calcium sections deblurred in 3D or plane by plane.
std::vector<CrossSection> remeasured(const Volume<float>& ct, const Branch& b, CrossSectionParams p,
                                     std::vector<CrossSection> measured, bool in_3d) {
  p.calcium_deblur_3d = in_3d;
  remeasure_sections(ct, b, p, 0.4, {}, measured);
  return measured;
}

}  // namespace

TEST_CASE("a cropped region keeps its voxels and their physical frame", "[lumen][deconvolution]") {
  // The identity frame, and LPS axes with y and z flipped.
  for (const std::array<double, 9> dir : {std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1},
                                          std::array<double, 9>{1, 0, 0, 0, -1, 0, 0, 0, -1}}) {
    Volume<float> v = ball(2.0, dir);
    for (size_t q = 0; q < v.voxels(); ++q) v[q] += static_cast<float>(q % 7);  // every voxel its own
    const Volume<float> c = crop_region(v, {4, 5, 6}, {20, 18, 40});            // the last index clamped
    REQUIRE(c.geometry().size == std::array<int64_t, 3>{17, 14, 19});
    CHECK(c(0, 0, 0) == v(4, 5, 6));
    CHECK(c(16, 13, 18) == v(20, 18, 24));
    for (const std::array<double, 3> p : {std::array<double, 3>{0.1, -0.2, 0.3}, std::array<double, 3>{-2.05, 0.7, 1.9}})
      CHECK(sample_linear(c, p) == Approx(sample_linear(v, p)));
  }
}

TEST_CASE("the voxels' own PSF: the rays' sigma less linear interpolation's variance h^2 / 6", "[lumen][deconvolution]") {
  const auto s = voxel_psf_sigma_mm(0.4, {0.3, 0.3, 0.6});
  CHECK(s[0] == Approx(std::sqrt(0.16 - 0.09 / 6)));
  CHECK(s[2] == Approx(std::sqrt(0.16 - 0.36 / 6)));
  CHECK(voxel_psf_sigma_mm(0.2, {1.0, 1.0, 1.0})[0] == Approx(0.1));  // at least half the rays' sigma
}

TEST_CASE("Richardson-Lucy in 3D: closer to the ball than its blur, flux kept, a flat region unchanged", "[lumen][deconvolution]") {
  const double s = 0.4;
  const std::array<double, 3> sigma{s, s, s};
  const double floor_hu = -400;
  {
    const Volume<float> truth = ball(1.0);
    Volume<float> blurred = truth.clone();
    gaussian_blur(blurred, s);
    const double ball_flux = flux(truth, -100);
    double previous = l1_distance(blurred, truth);
    for (int iterations : {5, 10, 40}) {
      CAPTURE(iterations);
      const Volume<float> sharp = deconvolve_region(blurred, sigma, iterations, floor_hu);
      const double err = l1_distance(sharp, truth);
      CHECK(err < previous);  // each more step goes on towards the ball
      previous = err;
      // The flux over the background, against the ball's own: kept.
      CHECK(flux(sharp, -100) == Approx(flux(blurred, -100)).margin(1e-3 * ball_flux));
    }
  }
  // The centre of a ball of radius R blurred by an isotropic Gaussian of sigma t reads,
  // from the chi distribution with three degrees of freedom,
  //   -100 + 500 (erf(u / sqrt 2) - sqrt(2 / pi) u exp(-u^2 / 2)),  u = R / t;
  // here t^2 = s^2 + (the voxels' own box, h^2 / 12 per axis, averaged): for R = 0.6 mm
  // 128 HU, 272 of its 500 lost. Ten steps give back most of the loss without
  // overshooting the ball's 400.
  const double R = 0.6;
  Volume<float> blurred = ball(R);
  gaussian_blur(blurred, s);
  const double t = std::sqrt(s * s + (0.09 + 0.09 + 0.16) / 3 / 12), u = R / t;
  const double centre = -100 + 500 * (std::erf(u / std::sqrt(2.0)) - std::sqrt(2 / std::numbers::pi) * u * std::exp(-u * u / 2));
  const float at_blurred = sample_linear(blurred, {0, 0, 0});
  const float at_sharp = sample_linear(deconvolve_region(blurred, sigma, 10, floor_hu), {0, 0, 0});
  CAPTURE(centre, at_blurred, at_sharp);
  CHECK(at_blurred == Approx(centre).margin(3));
  CHECK(400 - at_sharp < 0.5 * (400 - at_blurred));
  CHECK(at_sharp < 420);
  Volume<float> flat = ball(0);
  for (float& v : flat) v = 250;
  for (float v : deconvolve_region(flat, sigma, 10, floor_hu)) CHECK(v == Approx(250).margin(1e-3));
  CHECK(l1_distance(deconvolve_region(blurred, sigma, 0, floor_hu), blurred) == 0);
}

TEST_CASE("a region cropped 5 sigmas beyond the part sampled deblurs there as the whole volume does", "[lumen][deconvolution]") {
  // cross_section.cpp's kRegionMarginSigmas: Richardson-Lucy's ten steps carry the crop's
  // replicated border inward beyond one kernel's 3 sigmas (when written: up to 0.19 HU
  // off at 3 sigmas, 0.02 HU at 5).
  const double s = 0.4;
  Volume<float> blurred = ball(1.2);
  gaussian_blur(blurred, s);
  const std::array<double, 3> sigma{s, s, s};
  const Volume<float> whole = deconvolve_region(blurred, sigma, 10, -400);
  // The part sampled: the ball and 0.3 mm around it, index 15 +- 5 in x and y, 12 +- 4 in z.
  auto largest_difference = [&](double margin_sigmas) {
    const int mx = static_cast<int>(std::ceil(margin_sigmas * s / 0.3)), mz = static_cast<int>(std::ceil(margin_sigmas * s / 0.4));
    const Volume<float> part = deconvolve_region(crop_region(blurred, {10 - mx, 10 - mx, 8 - mz}, {20 + mx, 20 + mx, 16 + mz}), sigma, 10, -400);
    double d = 0;
    for (int64_t z = 8; z <= 16; ++z)
      for (int64_t y = 10; y <= 20; ++y)
        for (int64_t x = 10; x <= 20; ++x)
          d = std::max(d, double(std::abs(part(x - 10 + mx, y - 10 + mx, z - 8 + mz) - whole(x, y, z))));
    return d;
  };
  const double at3 = largest_difference(3), at5 = largest_difference(5);
  CAPTURE(at3, at5);
  CHECK(at5 < 0.1);
  CHECK(at3 > at5);
}

TEST_CASE("short calcified stenoses: deblurred in 3D, their throats read closer than deblurred plane by plane", "[lumen][section]") {
  auto p = LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {})).cross_section;
  // 3.2 and 4.6 mm vessels in fat, 50 and 70 % stenoses, cosine-shaped over 3 or 5 mm,
  // at the 0.4 mm PSF: the lumen (radius rl(x)) centred, with calcium (750 HU) over the
  // plaque's far two thirds, or against the wall, with calcium in the plaque's far half;
  // non-calcified plaque (45 HU) in the rest. Blurred along the vessel too, the throat is
  // filled from its wider neighbours and from the calcium beyond it
  // (volume_deconvolution.h); a plane deblurred in 2D keeps both. Over the 16 scenes,
  // when written: the throat's diameter off by 0.193 mm (RMS) in 3D, 0.296 mm in 2D,
  // closer in 13. (In a 2.5 mm vessel both read its centred lumen at 60 % of its
  // diameter: docs/lumen-profile.md, "Known limits".)
  const double xc = 11;
  double sq3 = 0, sq2 = 0;
  int closer = 0, scenes = 0;
  for (double R : {1.6, 2.3})
    for (double o : {0.5, 0.7})
      for (double len : {3.0, 5.0})
        for (bool eccentric : {false, true}) {
          const double r0 = R * (1 - o);
          auto rl = [&](double x) {
            const double t = x - xc;
            return std::abs(t) >= len / 2 ? R : R - (R - r0) * 0.5 * (1 + std::cos(2 * std::numbers::pi * t / len));
          };
          auto ct = straight_scene(0.35, [&](double x, double y, double z) {
            const double d = std::hypot(y, z), r = rl(x);
            if (d >= R) return -100.0;
            if (std::hypot(y - (eccentric ? R - r : 0.0), z) < r) return 400.0;
            return (eccentric ? y < -0.2 : y < -0.3 * d) ? 750.0 : 45.0;
          });
          const Branch b = axis_branch(ct, R);
          size_t mid = 0;
          for (size_t k = 0; k < b.points.size(); ++k)
            if (std::abs(b.points[k].arc_mm - xc) < std::abs(b.points[mid].arc_mm - xc)) mid = k;
          const auto measured = measure_cross_sections(ct, b, p);
          REQUIRE(measured[mid].holds_calcium);
          const auto in_3d = remeasured(ct, b, p, measured, true), in_2d = remeasured(ct, b, p, measured, false);
          CHECK(in_3d[mid].holds_calcium);
          const double e3 = diameter(in_3d[mid]) - 2 * r0, e2 = diameter(in_2d[mid]) - 2 * r0;
          sq3 += e3 * e3, sq2 += e2 * e2, ++scenes;
          closer += std::abs(e3) < std::abs(e2);
          if (R == 2.3 && o == 0.7 && len == 3.0 && !eccentric) {
            // The along-vessel fill on its own: the concentric 70 % over 3 mm in 4.6 mm.
            CAPTURE(e3, e2);
            CHECK(e3 < e2 - 0.1);
          }
        }
  const double rms3 = std::sqrt(sq3 / scenes), rms2 = std::sqrt(sq2 / scenes);
  CAPTURE(rms3, rms2, closer);
  CHECK(rms3 < rms2 - 0.05);
  CHECK(closer >= 11);
  CHECK(rms3 < 0.25);
}

TEST_CASE("the 3D pass measures a calcium section on the deblurred CT, and without steps not at all", "[lumen][section]") {
  auto p = LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {})).cross_section;
  auto ct = straight_scene(0.35, [&](double x, double y, double z) {
    const double d = std::hypot(y, z);
    if (d >= 1.6) return -100.0;
    if (std::abs(x - 11) > 2 || std::hypot(y - 0.5, z) < 0.8) return 400.0;
    return y < -0.2 ? 750.0 : 45.0;
  });
  const Branch b = axis_branch(ct, 1.6);
  const auto measured = measure_cross_sections(ct, b, p);
  const size_t mid = measured.size() / 2;
  REQUIRE(measured[mid].holds_calcium);
  const auto in_3d = remeasured(ct, b, p, measured, true), in_2d = remeasured(ct, b, p, measured, false);
  CHECK(in_3d[mid].area_mm2 != measured[mid].area_mm2);
  CHECK(in_3d[mid].area_mm2 != in_2d[mid].area_mm2);
  CHECK(in_3d[mid].holds_calcium);
  p.calcium_deblur_iterations = 0;
  p.calcium_deblur_3d = true;
  auto unchanged = measured;
  remeasure_sections(ct, b, p, 0.4, {}, unchanged);
  CHECK(unchanged[mid].area_mm2 == measured[mid].area_mm2);
}
