#pragma once
// The Hessian engine: Gaussian-prefiltered second derivatives with sigma in mm
// (sigma/spacing per axis, so anisotropic CT works), truncated to a w x w x w window
// (w odd, in voxels, as in Tables 3.5/3.6), then per-voxel eigenvalues sorted
// l1 >= l2 >= l3 (bright tubes: l2, l3 < 0) and optionally the eigenvalue gradient
// magnitude G_l1 = |grad l1| of eq. 3.3.
//
// Separable float32 filtering (z, then y, then x passes) over z-slabs in parallel
// (TBB): each slab is filtered with its halo and reduced to eigenvalues before the
// next, so memory is bounded by the slab size, not by six Hessian volumes.
//
// Borders: the volume is extended by replicating its border voxels (clamped
// indices) in every axis. G_l1 uses central differences of l1 in index units (per
// voxel), one-sided at the volume border.
//
// Units: derivatives are physical (per mm^2), times sigma_mm^2 when scale_normalized
// (Lindeberg's gamma = 1 normalisation: a profile of width s filtered at sigma = s
// gives the same response at every s), times intensity_scale (the intensity
// normalisation, e.g. 1/4096 for 12-bit CT, folded into the kernels).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "framework/render/compute_backend.h"
#include "framework/volume/volume.h"

namespace stenomap {

struct HessianOptions {
  double sigma_mm = 1.0;
  int window = 13;                // odd, voxels
  bool scale_normalized = true;   // multiply by sigma_mm^2
  double intensity_scale = 1.0;   // multiplies the intensities before differentiation
  bool gradient = false;          // also compute G_l1
  int64_t slab = 0;               // slices per slab; 0 = automatic
  // Optional voxel mask (x fastest, the whole grid): eigenvalues are computed only from
  // the first to the last active voxel of each row and are 0 elsewhere, and slices
  // without one are not filtered at all. Exact there; not combinable with `gradient`.
  const uint8_t* active = nullptr;
  ComputeBackend backend = ComputeBackend::Cpu;
  int64_t gpu_bytes = 0;  // the GL backend's buffer budget per slab; 0 = 512 MB
};

// Writes input slice z (0 <= z < nz, x fastest) into `out` (nx*ny floats). The engine
// calls it once per slice and slab; a default provider copies the volume's slice.
using SliceProvider = std::function<void(int64_t z, float* out)>;

// Eigenvalues of slices [z0, z1) of the volume, x fastest; g is null unless requested.
struct EigenSlab {
  int64_t z0 = 0, z1 = 0;
  const float* l1 = nullptr;
  const float* l2 = nullptr;
  const float* l3 = nullptr;
  const float* g = nullptr;
};

// Calls `consumer` once per slab, concurrently from several threads on disjoint slabs.
void for_each_eigen_slab(const Geometry& grid, const SliceProvider& input, const HessianOptions& opt,
                         const std::function<void(const EigenSlab&)>& consumer);

// Whole-volume eigen fields (16 bytes per voxel with the gradient).
struct EigenFields {
  Volume<float> l1, l2, l3, g;  // g empty unless requested
  size_t bytes() const { return (l1.voxels() + l2.voxels() + l3.voxels() + g.voxels()) * sizeof(float); }
};

EigenFields compute_eigen_fields(const Volume<float>& image, const HessianOptions& opt,
                                 const SliceProvider& input = nullptr);

// The default provider: slice z of `image`.
SliceProvider slices_of(const Volume<float>& image);

}  // namespace stenomap
