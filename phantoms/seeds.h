#pragma once
// Derived seeds: every random stream of a phantom (noise per slice, tortuosity per
// vessel) has its own generator seeded from the user's seed and a stable key, so
// results do not depend on generation order or thread scheduling.
#include <cstdint>
#include <string>

namespace stenomap::phantoms {

// SplitMix64 finaliser of a + golden-ratio * (b + 1): well-mixed 64-bit seeds.
inline uint64_t mix_seed(uint64_t a, uint64_t b) {
  uint64_t z = a + 0x9e3779b97f4a7c15ULL * (b + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// FNV-1a of a name (stable across platforms, unlike std::hash).
inline uint64_t name_seed(const std::string& s) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

}  // namespace stenomap::phantoms
