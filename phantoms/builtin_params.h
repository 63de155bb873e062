#pragma once
// Declared parameters shared by the built-in phantoms: voxel spacing and the scanner
// model (blur, noise, partial-volume supersampling).
#include <array>

#include "framework/registry/parameter.h"
#include "phantoms/scene.h"

namespace stenomap::phantoms {

// spacing_mm (in-plane) and slice_mm.
ParamSchema spacing_params(double in_plane_mm, double slice_mm);
std::array<double, 3> read_spacing(const ParamSet& p);

// noise_hu, noise_correlation_mm, blur_mm, supersample.
ParamSchema imaging_params(double noise_hu, double noise_correlation_mm);
Imaging read_imaging(const ParamSet& p);

ParamSchema concat(ParamSchema a, const ParamSchema& b);

}  // namespace stenomap::phantoms
