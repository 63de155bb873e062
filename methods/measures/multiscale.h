#pragma once
// Multi-scale vesselness: the maximum over `sigmas` (mm) of a per-voxel measure of the
// sorted eigenvalues, each scale's Hessian truncated at `truncate` sigmas.
#include <functional>
#include <vector>

#include "methods/measures/measure.h"
#include "methods/measures/preprocessing.h"

namespace stenomap {

struct ScaleContext {
  const EigenFields& fields;
  double sigma_mm;
};

// Called once per scale before the per-voxel loop (e.g. Jerman's max(l3) or Frangi's
// automatic c); returns the per-voxel function for that scale.
using ScaleMeasure = std::function<std::function<float(float, float, float)>(const ScaleContext&)>;

Volume<float> max_over_scales(const Volume<float>& image, const std::vector<double>& sigmas, double truncate,
                              const Preprocessing& pre, MeasureContext& ctx, const ScaleMeasure& measure);

// The parameters every comparison measure declares: sigmas, truncate, intensity units.
ParamSchema multiscale_params(std::vector<double> default_sigmas);

// `bright`: bright tubes on a dark background (true) or dark tubes (false). A dark
// measure is the bright one of the negated eigenvalues, re-sorted: (l1, l2, l3) ->
// (-l3, -l2, -l1), so dark tubes on an image equal bright tubes on its negation.
ParamSpec polarity_param();
struct Eigenvalues {
  float l1, l2, l3;
};
inline Eigenvalues as_bright(bool bright, float l1, float l2, float l3) {
  return bright ? Eigenvalues{l1, l2, l3} : Eigenvalues{-l3, -l2, -l1};
}

}  // namespace stenomap
