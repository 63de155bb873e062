#pragma once
// The one way a measure gets its eigen fields: from the sweep's EigenFieldCache when
// there is one (computed once per dataset and options, kept for later points), else
// computed for this call. Two shapes of the same thing:
//   eigen_fields       whole fields, for measures that need a scale's maximum first
//                      (Frangi's automatic c, Jerman's max l3) or every voxel at once;
//   for_each_eigen_part the fields in disjoint z-parts, concurrently: streamed through
//                      slabs without a cache (memory bounded by the slab, `active`
//                      honoured), the cached fields cut into parts with one.
// And the two option helpers every pass shares.
#include <functional>
#include <memory>
#include <string>

#include "methods/hessian/eigen_cache.h"
#include "methods/hessian/hessian_eigen.h"

namespace stenomap {

// The Hessian options of one scale: sigma in mm, window in voxels, sigma^2 normalisation,
// and the intensity normalisation folded into the kernels.
HessianOptions hessian_options(double sigma_mm, int window, bool scale_normalized, double intensity_scale);

// The window of a scale k times a base scale: the half-width scaled and rounded, odd.
int scaled_window(int window, double k);

// `input_tag` names the input transform for the cache key (Preprocessing::tag()).
std::shared_ptr<const EigenFields> eigen_fields(const Volume<float>& image, const HessianOptions& opt,
                                                const std::string& input_tag, const SliceProvider& input,
                                                EigenFieldCache* cache);

void for_each_eigen_part(const Volume<float>& image, const HessianOptions& opt, const std::string& input_tag,
                         const SliceProvider& input, EigenFieldCache* cache,
                         const std::function<void(const EigenSlab&)>& consumer);

}  // namespace stenomap
