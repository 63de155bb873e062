#pragma once
// --backend auto|cpu|gl: where the Hessian engine runs, for map, measure, sweep and
// bench map. `auto` (the default) is gl when EGL finds a GPU that offers OpenGL 4.5 and
// cpu otherwise: Mesa's llvmpipe runs the GL path (the equality tests use it) but more
// slowly than the CPU engine, so it is never chosen by itself.
#include <string>

#include <CLI/CLI.hpp>

#include "methods/hessian/hessian_eigen.h"

namespace stenomap::cli {

void add_backend_option(CLI::App* app, std::string& backend);

// The backend `name` names, `auto` resolved as above (hessian_backend_from).
HessianBackend resolve_backend(const std::string& name);

}  // namespace stenomap::cli
