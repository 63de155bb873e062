#pragma once
// The Hessian engine on OpenGL 4.5 compute shaders (HessianOptions::backend = Gl): the
// same corrected kernels (gaussian_kernels.h), window, scale and intensity
// normalisation, border replication and slab contract as the CPU engine
// (hessian_eigen.h), so a measure gets the same eigen fields from either.
//
// Per slab of slices, with its halo of window/2 slices (border-replicated on upload):
//   pass z   orders 0, 1, 2 along z of the input                   -> 3 fields
//   pass y   (y order, z order) 00, 10, 20, 01, 11, 02             -> 6 fields
//   pass x   the six Hessian components, scaled by the spacings, and their
//            eigenvalues l1 >= l2 >= l3                            -> 3 fields
//   pass g   G_l1 = |grad l1| by central differences (when asked)
//   pass m   optionally, a per-voxel measure of them (GlVoxelMeasure)  -> 1 field
// then the slab is read back and handed to the consumer. Slabs are sized so that their
// buffers fit `HessianOptions::gpu_bytes`: a volume larger than GPU memory is processed
// slab by slab, as the CPU engine does.
//
// Eigenvalues: Smith's trigonometric method as on the CPU, in double where GLSL has it.
// GLSL has no double acos/cos, so the float angle only seeds the root farthest from
// the other two (l1 when det >= 0, else l3); two Newton steps on the characteristic
// cubic (its slope there is at least 6 in units of the deviator's norm) make it exact
// to double, and the other two roots come from the quadratic left over, in double. The
// result agrees with the CPU engine's to float rounding (tests/methods/hessian).
#include <string>
#include <utility>
#include <vector>

#include "methods/hessian/hessian_eigen.h"

namespace stenomap {

// Same contract as for_each_eigen_slab; the consumer is called from the calling thread,
// one slab after another. A runtime error (subject render::kGlUnavailable) when there
// is no OpenGL 4.5 here.
void gl_for_each_eigen_slab(const Geometry& grid, const SliceProvider& input, const HessianOptions& opt,
                            const std::function<void(const EigenSlab&)>& consumer);

// A per-voxel measure of the eigenvalues that runs on the GPU after the engine's passes,
// so that one float per voxel is read back instead of three (or four). `glsl` defines
//   float voxel_measure(float l1, float l2, float l3, float g)
// (g is G_l1 when HessianOptions::gradient, else 0) and declares `uniform float` names,
// which `uniforms` sets. The GLSL twins of eigen_measures.h are in
// methods/measures/eigen_measures_glsl.h.
struct GlVoxelMeasure {
  std::string glsl;
  std::vector<std::pair<std::string, float>> uniforms;
};

// Values of slices [z0, z1), x fastest, computed at every voxel whether `active` or not
// (the consumer reads the voxels it needs).
using MeasureSlabConsumer = std::function<void(int64_t z0, int64_t z1, const float* values)>;

void gl_for_each_measure_slab(const Geometry& grid, const SliceProvider& input, const HessianOptions& opt,
                              const GlVoxelMeasure& measure, const MeasureSlabConsumer& consumer);

}  // namespace stenomap
