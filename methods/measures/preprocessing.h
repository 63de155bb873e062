#pragma once
// What happens to the intensities before differentiation.
//
// Intensity normalisation (docs/method-notes.md): the dissertation's thresholds
// (T_noise = 0.0035 ...) are only meaningful in stated units. Modes:
//   ct12bit  (HU + 1024) / 4096, the 12-bit CT range mapped to [0, 1] (default)
//   window   clamp(HU, lo, hi) mapped to [0, 1]
//   none     raw values
// The linear part is folded into the Hessian kernels (no extra volume); clamping and
// calcium suppression are applied slice by slice as the engine reads its input.
//
// Calcium suppression (a repair, for calcified and mixed plaque): voxels above
// calcium_hu, dilated by calcium_dilation voxels, read as soft_tissue_hu, so a
// calcified plaque narrows the bright lumen like a non-calcified one.
#include <cstdint>
#include <string>

#include "framework/registry/parameter.h"
#include "methods/hessian/hessian_eigen.h"

namespace stenomap {

struct Preprocessing {
  std::string normalization = "ct12bit";
  double window_lo_hu = -1024, window_hi_hu = 3071;
  bool suppress_calcium = false;
  double calcium_hu = 550, soft_tissue_hu = 40;
  int calcium_dilation = 1;

  static Preprocessing from(const ParamSet& p, bool with_calcium);
  double intensity_scale() const;  // folded into HessianOptions::intensity_scale
  std::string tag() const;         // identifies the input transform in cache keys
};

// The engine's input for `image` under `pre` (calcium mask built here when asked).
// The returned provider references `image` and owns the mask.
SliceProvider preprocessed_slices(const Volume<float>& image, const Preprocessing& pre);

ParamSchema intensity_params();
ParamSchema calcium_params(bool suppress_by_default);

}  // namespace stenomap
