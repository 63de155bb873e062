#pragma once
// Phantom spec files (YAML): one dataset, or `datasets:` with a list of them, each a
// scene built from a coronary template and/or explicit vessels, tubes, blobs, a heart
// shell and stenoses. The schema is in docs/phantoms.md. Every error is a usage error
// "file:line:col: message" (unknown key, obstruction 1.3, a vessel leaving the volume).
#include <cstdint>
#include <string>
#include <vector>

#include "phantoms/scene.h"

namespace stenomap::phantoms {

// `seed` drives the tortuosity (per dataset and vessel); `file` names the text in errors.
std::vector<Scene> parse_spec(const std::string& text, const std::string& file, uint64_t seed);
std::vector<Scene> load_spec(const std::string& path, uint64_t seed);

}  // namespace stenomap::phantoms
