#include "framework/volume/connectivity.h"

#include <fmt/format.h>

#include "framework/util/error.h"

namespace stenomap {

Connectivity connectivity_from_int(int64_t n, const char* key) {
  if (n == 6) return Connectivity::Face;
  if (n == 18) return Connectivity::Edge;
  if (n == 26) return Connectivity::Vertex;
  throw usage_error(key, fmt::format("expected 6, 18 or 26, got {}", n));
}

}  // namespace stenomap
