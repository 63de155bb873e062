#include "methods/measures/multiscale.h"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "methods/hessian/eigen_source.h"

namespace stenomap {

ParamSpec polarity_param() {
  return bool_param("bright", true, "bright tubes on a dark background (false: dark tubes)");
}

ParamSchema multiscale_params(std::vector<double> default_sigmas) {
  ParamSchema s{float_list_param("sigmas", std::move(default_sigmas), 0.01, 20, "mm", "Gaussian scales; the response is the maximum"),
                float_param("truncate", 3.0, 1.0, 6.0, "sigmas", "kernel half-width in sigmas (window = 2 ceil(truncate sigma/spacing) + 1)")};
  for (auto& p : intensity_params()) s.push_back(p);
  return s;
}

namespace {

// On a flat image the filtering leaves eigenvalues of float-rounding size (measured:
// ||l|| ~ 3e-8 of the input's magnitude at 300 and 3000 HU, sigma 0.5 and 1.5 mm). Measures that normalise per scale (Jerman's
// tau max(-l3), Frangi's automatic c) would blow that up to a response of ~1, so a
// scale whose largest eigenvalue norm stays below kFlatScale x the largest input
// magnitude (in the normalised units) has no structure and contributes nothing.
constexpr double kFlatScale = 1e-4;

bool flat(const EigenFields& f, double input_magnitude) {
  float max_norm = 0.f;
  for (size_t i = 0; i < f.l1.voxels(); ++i) max_norm = std::max(max_norm, std::abs(f.l1[i]) + std::abs(f.l2[i]) + std::abs(f.l3[i]));
  return max_norm <= kFlatScale * input_magnitude;
}

double input_magnitude(const Volume<float>& image, const Preprocessing& pre) {
  float m = 0.f;
  for (float v : image) m = std::max(m, std::abs(v));
  return m * pre.intensity_scale();
}

}  // namespace

void for_each_scale(const Volume<float>& image, const std::vector<double>& sigmas, double truncate,
                    const Preprocessing& pre, MeasureContext& ctx, const std::function<void(const ScaleContext&)>& scale) {
  const double min_spacing = *std::min_element(image.geometry().spacing.begin(), image.geometry().spacing.end());
  const SliceProvider input = preprocessed_slices(image, pre);
  const double magnitude = input_magnitude(image, pre);
  for (double sigma : sigmas) {
    const int window = 2 * static_cast<int>(std::ceil(truncate * sigma / min_spacing)) + 1;
    HessianOptions h = hessian_options(sigma, window, true, pre.intensity_scale());
    h.backend = ctx.backend;
    const auto fields = eigen_fields(image, h, pre.tag(), input, ctx.cache);
    if (flat(*fields, magnitude)) continue;
    scale(ScaleContext{*fields, sigma});
  }
}

}  // namespace stenomap
