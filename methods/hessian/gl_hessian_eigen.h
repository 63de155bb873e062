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
#include "methods/hessian/hessian_eigen.h"

namespace stenomap {

// Same contract as for_each_eigen_slab; the consumer is called from the calling thread,
// one slab after another. A runtime error (subject render::kGlUnavailable) when there
// is no OpenGL 4.5 here.
void gl_for_each_eigen_slab(const Geometry& grid, const SliceProvider& input, const HessianOptions& opt,
                            const std::function<void(const EigenSlab&)>& consumer);

}  // namespace stenomap
