#include "framework/render/compute_backend.h"

#include "framework/render/gl_compute.h"
#include "framework/util/error.h"

namespace stenomap {

ComputeBackend compute_backend_from(const std::string& name, const char* key) {
  if (name == "cpu") return ComputeBackend::Cpu;
  if (name == "gl") return ComputeBackend::Gl;
  if (name == "auto") return render::gl_gpu_available() ? ComputeBackend::Gl : ComputeBackend::Cpu;
  throw usage_error(key, "expected cpu, gl or auto, got '" + name + "'");
}

const char* to_string(ComputeBackend b) { return b == ComputeBackend::Gl ? "gl" : "cpu"; }

}  // namespace stenomap
