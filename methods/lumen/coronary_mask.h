#pragma once
// The coronary lumen mask that the centrelines follow:
//   1. bright: G_s * I >= the model's lumen threshold, smoothed by a Gaussian of
//      smooth_mm so that noise in soft tissue near the threshold (myocardium of a
//      low-contrast scan) does not join into a sponge (calcium included, so a calcified
//      lesion does not cut the vessel);
//   2. wide structures removed: voxels deeper than max_diameter_mm / 2 inside the mask
//      (aorta, chambers) are cores; every mask voxel within max_diameter_mm / 2 + 1 mm
//      of a core is "wide" and not coronary;
//   3. 26-connected components smaller than min_component_mm3 dropped (noise).
#include <cstdint>
#include <vector>

#include "framework/volume/volume.h"
#include "framework/render/compute_backend.h"
#include "methods/lumen/intensity_model.h"

namespace stenomap {

// The wide structures' margin beyond their cores' reach (their blurred wall's crust).
inline constexpr double kWideMarginMm = 1.0;

struct CoronaryMaskParams {
  double max_diameter_mm = 0, min_component_mm3 = 0, smooth_mm = 0;
  ComputeBackend backend = ComputeBackend::Cpu;  // where the smoothing before the threshold runs
};

struct CoronaryMask {
  Volume<uint8_t> lumen;   // 1 = coronary lumen candidate
  // Signed distance (mm) to the wide structures: distance to a core - max_diameter_mm / 2
  // - kWideMarginMm, so <= 0 on and in them (in (-kWideMarginMm, 0] in their margin, at
  // most -kWideMarginMm within their cores' reach); empty when there is none.
  Volume<float> to_wide_mm;
};

CoronaryMask coronary_mask(const Volume<float>& ct, const IntensityModel& model, const CoronaryMaskParams& p);

// 26-connected components of a mask: voxel indices of each, largest first.
std::vector<std::vector<size_t>> connected_components(const Volume<uint8_t>& mask);

}  // namespace stenomap
