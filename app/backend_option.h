#pragma once
// --backend auto|cpu|gl: where per-voxel compute runs (the Hessian engine and its
// measures, the lumen detector's mask), for map, measure, lesions, sweep and bench map.
// `auto` (the default) is gl when EGL finds a GPU that offers OpenGL 4.5 and cpu
// otherwise (framework/render/compute_backend.h).
#include <string>

#include <CLI/CLI.hpp>

#include "framework/render/compute_backend.h"

namespace stenomap::cli {

void add_backend_option(CLI::App* app, std::string& backend);

// The backend `name` names, `auto` resolved as above (compute_backend_from).
ComputeBackend resolve_backend(const std::string& name);

}  // namespace stenomap::cli
