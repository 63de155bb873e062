#pragma once
// The JSON that accompanies each phantom (<name>.json): grid, imaging, vessels, every
// segment with its reference grade, every stenosis with its label (0 when < 50 %),
// obstruction, plaque type and measured calcium share, length, segment and centre.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "phantoms/scene.h"
#include "phantoms/scene_sampler.h"

namespace stenomap::phantoms {

// plaque_voxels / calcium_voxels: per scene stenosis, the voxels (by centre) of its
// plaque and of the calcium in it.
// The fields every dataset JSON starts with: name, generator and code versions, seed,
// grid (size, spacing, origin, direction) and intensity units.
nlohmann::json dataset_header(const std::string& name, const Geometry& grid, uint64_t seed, const std::string& units);

nlohmann::json describe_dataset(const Scene& scene, const SceneSampler& sampler, const std::vector<int64_t>& plaque_voxels,
                                const std::vector<int64_t>& calcium_voxels, uint64_t seed);

}  // namespace stenomap::phantoms
