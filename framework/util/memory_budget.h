#pragma once
// Memory preflight: before a command allocates its volumes, its peak need is estimated
// from the image header and compared with the memory this process may still use. A need
// that does not fit is refused at once, in one line, before a voxel is read or
// decompressed (a 16 MB compressed file whose header claims 1600^3 floats ran 202 s to a
// 16 GB peak before ITK said "out of memory").
//
// Available memory: the smallest of
//   - MemAvailable of /proc/meminfo;
//   - the cgroup's limit less its usage (v2: memory.max - memory.current; v1:
//     memory.limit_in_bytes - memory.usage_in_bytes), where a limit is set;
//   - the address-space limit (RLIMIT_AS) less this process's virtual size (VmSize);
// or the --max-memory budget when one is set (it replaces the estimate; 0: no check).
// Need: voxels x bytes per voxel of the command's pipeline at its peak, the input
// included (the costs below, measured in docs/performance.md).
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace stenomap {

// Peak bytes per input voxel, the input included.
struct MemoryCost {
  double bytes_per_voxel = 0;
  const char* what = "";  // what needs it, for the message: "`stenomap map`"
};

// Reading: the float volume (4) and ITK's buffer of the stored type, with the compressed
// data beside it (at most the stored size again).
inline double read_bytes_per_voxel(double stored_bytes) { return 4.0 + 2.0 * stored_bytes; }
// A map or the lesion detector: 4 for the input and at most 12 beyond it (measured at
// 512x512x300: stenosis_map 9.5, lumen_profile 10.0-11.0 bytes per voxel beyond).
inline constexpr double kMapBytesPerVoxel = 16.0;

// What this process may still allocate; nullopt when nothing can be read (no /proc).
std::optional<uint64_t> available_memory_bytes();

// --max-memory: the budget the preflight plans with instead of its estimate; 0 turns the
// check off; nullopt restores the estimate.
void set_memory_budget(std::optional<uint64_t> bytes);

// "16G", "512M", "2.5G", "64k", "1000000" (bytes; binary units: k = 1024). Throws a
// usage error naming `option` on anything else.
uint64_t parse_memory_size(const std::string& text, const std::string& option = "--max-memory");

// "1.5 GB" (binary units, one decimal).
std::string format_bytes(double bytes);

// Throws a runtime error naming `path` when size[0] x size[1] x size[2] voxels x
// bytes_per_voxel does not fit.
void check_memory(const std::string& path, const std::array<int64_t, 3>& size, double bytes_per_voxel, const std::string& what);

}  // namespace stenomap
