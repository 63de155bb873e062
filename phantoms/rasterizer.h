#pragma once
// Samples a Scene on its voxel grid: the ideal HU volume with partial volume from
// supersampling in the voxels that a boundary crosses, then the scanner blur and noise
// (imaging.h); the vessel mask, truth labels and segment ids; and the dataset's JSON.
#include <cstdint>

#include "phantoms/phantom.h"
#include "phantoms/scene.h"

namespace stenomap::phantoms {

// `seed` drives the noise only (tortuosity is already in the scene's centrelines).
PhantomDataset rasterize_scene(const Scene& scene, uint64_t seed);

}  // namespace stenomap::phantoms
