#pragma once
// Multi-scale vesselness: the maximum over `sigmas` (mm) of a per-voxel measure of the
// sorted eigenvalues, each scale's Hessian truncated at `truncate` sigmas.
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <functional>
#include <vector>

#include "methods/measures/measure.h"
#include "methods/measures/preprocessing.h"

namespace stenomap {

struct ScaleContext {
  const EigenFields& fields;
  double sigma_mm;
};

// Calls `scale` once per sigma with that scale's eigen fields (from the sweep's cache or
// computed), each Hessian truncated at `truncate` sigmas; a flat scale (no structure) is
// skipped.
void for_each_scale(const Volume<float>& image, const std::vector<double>& sigmas, double truncate,
                    const Preprocessing& pre, MeasureContext& ctx, const std::function<void(const ScaleContext&)>& scale);

// The maximum over the scales of a per-voxel measure. `make(scale)` runs once per scale
// (e.g. Jerman's max(l3) or Frangi's automatic c) and returns the per-voxel function
// float(l1, l2, l3), a lambda inlined into the voxel loop (no call through std::function).
template <class MakeVoxelMeasure>
Volume<float> max_over_scales(const Volume<float>& image, const std::vector<double>& sigmas, double truncate,
                              const Preprocessing& pre, MeasureContext& ctx, MakeVoxelMeasure make) {
  Volume<float> out = image.like<float>(0.f);
  for_each_scale(image, sigmas, truncate, pre, ctx, [&](const ScaleContext& s) {
    const auto fn = make(s);
    const EigenFields& f = s.fields;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, out.voxels(), 1 << 15), [&](const auto& r) {
      for (size_t i = r.begin(); i != r.end(); ++i) out[i] = std::max(out[i], fn(f.l1[i], f.l2[i], f.l3[i]));
    });
  });
  return out;
}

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
