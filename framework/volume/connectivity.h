#pragma once
// Voxel connectivity in 3-D: 6 (faces), 18 (faces and edges) or 26 (faces, edges and
// corners).
#include <cstdint>

namespace stenomap {

enum class Connectivity { Face = 6, Edge = 18, Vertex = 26 };

// 6, 18 or 26; anything else is a usage error naming `key`.
Connectivity connectivity_from_int(int64_t n, const char* key = "connectivity");

inline int to_int(Connectivity c) { return static_cast<int>(c); }

}  // namespace stenomap
