#include "app/backend_option.h"

namespace stenomap::cli {

void add_backend_option(CLI::App* app, std::string& backend) {
  app->add_option("--backend", backend, "Where the Hessian engine runs: cpu, gl (OpenGL 4.5 compute) or auto (gl on a GPU, else cpu)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "cpu", "gl"}));
}

ComputeBackend resolve_backend(const std::string& name) { return compute_backend_from(name, "--backend"); }

}  // namespace stenomap::cli
