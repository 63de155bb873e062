#include "phantoms/builtin_params.h"

namespace stenomap::phantoms {

ParamSchema spacing_params(double in_plane_mm, double slice_mm) {
  return {float_param("spacing_mm", in_plane_mm, 0.05, 5, "mm", "in-plane voxel spacing (x and y)"),
          float_param("slice_mm", slice_mm, 0.05, 5, "mm", "slice spacing (z)")};
}

std::array<double, 3> read_spacing(const ParamSet& p) {
  return {p.get_float("spacing_mm"), p.get_float("spacing_mm"), p.get_float("slice_mm")};
}

ParamSchema imaging_params(double noise_hu, double noise_correlation_mm) {
  return {float_param("noise_hu", noise_hu, 0, 500, "HU", "standard deviation of the added Gaussian noise"),
          float_param("noise_correlation_mm", noise_correlation_mm, 0, 5, "mm", "Gaussian sigma correlating the noise (0: white)"),
          float_param("blur_mm", 0.4, 0, 5, "mm", "scanner PSF, Gaussian sigma"),
          int_param("supersample", 3, 1, 8, "", "k x k x k samples per boundary voxel (partial volume)")};
}

Imaging read_imaging(const ParamSet& p) {
  Imaging im;
  im.noise_hu = p.get_float("noise_hu");
  im.noise_correlation_mm = p.get_float("noise_correlation_mm");
  im.blur_mm = p.get_float("blur_mm");
  im.supersample = static_cast<int>(p.get_int("supersample"));
  return im;
}

ParamSchema concat(ParamSchema a, const ParamSchema& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace stenomap::phantoms
