#include "methods/measures/preprocessing.h"

#include <fmt/format.h>

#include <algorithm>

#include "framework/util/error.h"
#include "framework/volume/morphology.h"

namespace stenomap {

ParamSchema intensity_params() {
  return {choice_param("intensity_normalization", "ct12bit", {"ct12bit", "window", "none"},
                       "intensity units before differentiation: (HU+1024)/4096, a clamped HU window to [0,1], or raw"),
          float_param("window_lo_hu", -1024, -4000, 4000, "HU", "window mode: intensity mapped to 0"),
          float_param("window_hi_hu", 3071, -4000, 8000, "HU", "window mode: intensity mapped to 1")};
}

ParamSchema calcium_params(bool suppress_by_default) {
  return {bool_param("calcium_suppression", suppress_by_default,
                     "replace calcium (> calcium_hu, dilated) by soft_tissue_hu before the constriction pass"),
          float_param("calcium_hu", 550, 130, 3000, "HU", "calcium threshold of the suppression"),
          float_param("soft_tissue_hu", 40, -200, 300, "HU", "value written over suppressed calcium"),
          int_param("calcium_dilation", 1, 0, 5, "voxels", "dilation of the calcium mask")};
}

Preprocessing Preprocessing::from(const ParamSet& p, bool with_calcium) {
  Preprocessing pre;
  pre.normalization = p.get_string("intensity_normalization");
  pre.window_lo_hu = p.get_float("window_lo_hu");
  pre.window_hi_hu = p.get_float("window_hi_hu");
  if (pre.normalization == "window" && !(pre.window_hi_hu > pre.window_lo_hu))
    throw usage_error("window_hi_hu", "must be greater than window_lo_hu");
  if (with_calcium) {
    pre.suppress_calcium = p.get_bool("calcium_suppression");
    pre.calcium_hu = p.get_float("calcium_hu");
    pre.soft_tissue_hu = p.get_float("soft_tissue_hu");
    pre.calcium_dilation = static_cast<int>(p.get_int("calcium_dilation"));
  }
  return pre;
}

double Preprocessing::intensity_scale() const {
  if (normalization == "ct12bit") return 1.0 / 4096.0;
  if (normalization == "window") return 1.0 / (window_hi_hu - window_lo_hu);
  return 1.0;
}

std::string Preprocessing::tag() const {
  std::string t = normalization;
  if (normalization == "window") t += fmt::format(":{:g}:{:g}", window_lo_hu, window_hi_hu);
  if (suppress_calcium) t += fmt::format("+ca:{:g}:{:g}:{}", calcium_hu, soft_tissue_hu, calcium_dilation);
  return t;
}

SliceProvider preprocessed_slices(const Volume<float>& image, const Preprocessing& pre) {
  const bool window = pre.normalization == "window";
  if (!window && !pre.suppress_calcium) return slices_of(image);
  std::shared_ptr<Volume<uint8_t>> calcium;
  if (pre.suppress_calcium) {
    calcium = std::make_shared<Volume<uint8_t>>(image.like<uint8_t>());
    const float t = static_cast<float>(pre.calcium_hu);
    for (size_t i = 0; i < image.voxels(); ++i) (*calcium)[i] = image[i] > t;
    dilate_cube(*calcium, pre.calcium_dilation);
  }
  const float lo = static_cast<float>(pre.window_lo_hu), hi = static_cast<float>(pre.window_hi_hu);
  const float soft = static_cast<float>(pre.soft_tissue_hu);
  return [&image, calcium, window, lo, hi, soft](int64_t z, float* out) {
    const size_t slice = static_cast<size_t>(image.nx() * image.ny()), off = slice * static_cast<size_t>(z);
    const float* in = image.data() + off;
    for (size_t i = 0; i < slice; ++i) {
      float v = in[i];
      if (calcium && (*calcium)[off + i]) v = soft;
      out[i] = window ? std::clamp(v, lo, hi) : v;
    }
  };
}

}  // namespace stenomap
