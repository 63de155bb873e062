// The along-arc deconvolution of the lumen-area profile (methods/lumen/arc_deconvolution.h)
// and the PSF sigma read from a blurred tube's edges (cross_section.h: edge_width_mm).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "framework/registry/registry.h"
#include "methods/lumen/arc_deconvolution.h"
#include "methods/lumen/cross_section.h"
#include "methods/lumen/lesions.h"
#include "methods/lumen/lumen_profile.h"
#include "tests/methods/lumen/tube_scene.h"

using namespace stenomap;

namespace {

constexpr double kStep = 0.25;

// The area of a 3 mm vessel with a cosine-shaped diameter stenosis of `o` over `len` mm
// centred at arc 20 mm (the phantoms' default profile, phantoms/tube_model.cpp).
std::vector<double> stenosed_area(double o, double len, size_t n) {
  std::vector<double> a(n);
  for (size_t k = 0; k < n; ++k) {
    const double u = (k * kStep - 20.0) / len;
    const double p = std::abs(u) <= 0.5 ? 0.5 * (1 + std::cos(2 * std::numbers::pi * u)) : 0.0;
    const double r = 1.5 * (1 - o * p);
    a[k] = std::numbers::pi * r * r;
  }
  return a;
}

// Numerical G_s * a, ends held.
std::vector<double> blurred(const std::vector<double>& a, double s) {
  std::vector<double> out(a.size());
  const int n = static_cast<int>(a.size()), h = static_cast<int>(std::ceil(4 * s / kStep));
  for (int k = 0; k < n; ++k) {
    double acc = 0, ws = 0;
    for (int j = -h; j <= h; ++j) {
      const double w = std::exp(-0.5 * std::pow(j * kStep / s, 2));
      acc += w * a[std::clamp(k + j, 0, n - 1)], ws += w;
    }
    out[k] = acc / ws;
  }
  return out;
}

double degree_at_min(const std::vector<double>& a) {
  const double ref = 2 * std::sqrt(a.front() / std::numbers::pi);
  return 1 - 2 * std::sqrt(*std::min_element(a.begin(), a.end()) / std::numbers::pi) / ref;
}

}  // namespace

TEST_CASE("along-arc blur fills a short stenosis; Richardson-Lucy gives it back", "[lumen][deconvolution]") {
  const size_t n = 161;
  const std::vector<uint8_t> all(n, 1);
  for (double o : {0.5, 0.7, 0.8}) {
    CAPTURE(o);
    const auto truth = stenosed_area(o, 5.0, n);
    const auto seen = blurred(truth, 0.45);
    REQUIRE(degree_at_min(truth) == Approx(o).margin(1e-9));
    // The blur alone costs 70 % -> ~55 %, 80 % -> ~61 % (docs/lumen-profile.md).
    CHECK(degree_at_min(seen) < o - 0.03);
    const auto back = deconvolve_arc_profile(seen, all, kStep, 0.45, 20);
    CHECK(degree_at_min(back) == Approx(o).margin(0.05));
    CHECK(std::abs(degree_at_min(back) - o) < std::abs(degree_at_min(seen) - o) / 2);
    // Flux kept: the deconvolved profile blurs back to the measured one.
    const auto again = blurred(back, 0.45);
    for (size_t k = 20; k + 20 < n; ++k) CHECK(again[k] == Approx(seen[k]).epsilon(0.02));
  }
  // A healthy (flat) profile stays flat; sigma 0 or no iterations change nothing.
  const std::vector<double> flat(n, 7.0);
  for (double v : deconvolve_arc_profile(flat, all, kStep, 0.45, 50)) CHECK(v == Approx(7.0).epsilon(1e-9));
  const auto seen = blurred(stenosed_area(0.7, 5.0, n), 0.45);
  CHECK(deconvolve_arc_profile(seen, all, kStep, 0.0, 20) == seen);
  CHECK(deconvolve_arc_profile(seen, all, kStep, 0.45, 0) == seen);
}

TEST_CASE("unmeasured points neither pull nor push the deconvolution", "[lumen][deconvolution]") {
  const size_t n = 161;
  auto seen = blurred(stenosed_area(0.7, 5.0, n), 0.45);
  std::vector<uint8_t> use(n, 1);
  for (size_t k = 20; k < 40; ++k) use[k] = 0, seen[k] = 0;  // e.g. inside a parent's lumen: area 0
  const auto back = deconvolve_arc_profile(seen, use, kStep, 0.45, 20);
  for (size_t k = 20; k < 40; ++k) CHECK(back[k] == 0);  // kept as measured
  const auto full = deconvolve_arc_profile(blurred(stenosed_area(0.7, 5.0, n), 0.45), std::vector<uint8_t>(n, 1), kStep, 0.45, 20);
  for (size_t k = 60; k < 100; ++k) CHECK(back[k] == Approx(full[k]).epsilon(0.01));
}

TEST_CASE("the PSF sigma from a blurred tube's edges", "[lumen][deconvolution]") {
  const auto p = LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {}));
  for (double blur : {0.35, 0.45, 0.55}) {
    CAPTURE(blur);
    const double h = 0.35;
    const Volume<float> v =
        test::straight_scene(h, [](double, double y, double z) { return std::hypot(y, z) < 1.6 ? 400.0 : -100.0; }, blur);
    const Branch b = test::axis_branch(v, 1.6);
    const double sigma = psf_sigma_from_sections({measure_cross_sections(v, b, p.cross_section)}, 250.0);
    // The effective blur: the PSF with the voxel's box and the linear interpolation's
    // tent (variance h^2 / 12 + h^2 / 6).
    const double effective = std::sqrt(blur * blur + h * h / 4);
    CHECK(sigma == Approx(effective).epsilon(0.12));
  }
}

TEST_CASE("the noise's fragments in tissue do not set the PSF sigma", "[lumen][deconvolution]") {
  // A tree holds fragments of tissue whose noise crossed the lumen threshold; they are
  // dropped as not coronaries only later. Their sections' "edges" are the noise's
  // correlation length: counted, they outnumber the vessel's and shrink the PSF.
  const auto p = LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {}));
  const double h = 0.35, blur = 0.45;
  const Volume<float> tube =
      test::straight_scene(h, [](double, double y, double z) { return std::hypot(y, z) < 1.6 ? 400.0 : -100.0; }, blur);
  // Myocardium (100 HU) with 0.3 mm correlated noise, one draw per fragment.
  auto tissue = [&](unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 60.0);
    Volume<float> v(tube.geometry());
    for (float& x : v) x = static_cast<float>(100.0 + noise(rng));
    gaussian_blur(v, 0.3);
    return v;
  };
  std::vector<std::vector<CrossSection>> sections{measure_cross_sections(tube, test::axis_branch(tube, 1.6), p.cross_section)};
  const double alone = psf_sigma_from_sections(sections, 0.0);
  for (unsigned seed = 1; seed <= 6; ++seed) {  // six fragments for the one vessel
    const Volume<float> v = tissue(seed);
    sections.push_back(measure_cross_sections(v, test::axis_branch(v, 0.6), p.cross_section));
  }
  size_t fragment_widths = 0;
  for (size_t b = 1; b < sections.size(); ++b)
    for (const CrossSection& cs : sections[b]) fragment_widths += cs.edge_width_mm > 0;
  REQUIRE(fragment_widths > sections[0].size());  // the fragments hold the median
  CHECK(psf_sigma_from_sections(sections, 0.0) < 0.8 * alone);
  // Half the scan's 500 HU contrast, as the coronary test takes it (min_contrast_fraction).
  CHECK(psf_sigma_from_sections(sections, 250.0) == Approx(alone).epsilon(1e-12));
}
