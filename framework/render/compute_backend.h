#pragma once
// Where per-voxel compute runs: on the CPU (TBB, AVX2) or in OpenGL 4.5 compute shaders
// on the headless EGL context (framework/render/gl_compute.h), a GPU's or llvmpipe's.
// The Hessian engine (methods/hessian) and the lumen detector's mask (methods/lumen)
// take it; the CLI's --backend and Python's backend= name it.
#include <string>

namespace stenomap {

enum class ComputeBackend { Cpu, Gl };

// "cpu", "gl", or "auto": gl when EGL finds a GPU that offers OpenGL 4.5, else cpu
// (Mesa's llvmpipe runs the GL path, more slowly than the CPU, so auto never picks it).
// Anything else is a usage error naming `key`.
ComputeBackend compute_backend_from(const std::string& name, const char* key = "backend");
const char* to_string(ComputeBackend b);

}  // namespace stenomap
