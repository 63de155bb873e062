#include "framework/util/memory_budget.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

#include "framework/util/error.h"

namespace stenomap {
namespace {

std::mutex budget_mutex;
std::optional<uint64_t> budget;

// A "Key:   value kB" line of a /proc file, in bytes.
std::optional<uint64_t> proc_field(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + ":", 0) != 0) continue;
    std::istringstream s(line.substr(key.size() + 1));
    uint64_t v = 0;
    std::string unit;
    if (!(s >> v)) return std::nullopt;
    s >> unit;
    return unit == "kB" ? v * 1024 : v;
  }
  return std::nullopt;
}

// A file holding one number ("max" or missing: no limit).
std::optional<uint64_t> number_file(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max" || word.empty() || !std::isdigit(static_cast<unsigned char>(word[0])))
    return std::nullopt;
  try {
    return std::stoull(word);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<uint64_t> cgroup_room() {
  // v2 (the unified hierarchy, this process's own cgroup at /sys/fs/cgroup), then v1.
  for (auto [limit, usage] : {std::pair{"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"},
                              {"/sys/fs/cgroup/memory/memory.limit_in_bytes", "/sys/fs/cgroup/memory/memory.usage_in_bytes"}}) {
    const auto l = number_file(limit);
    if (!l || *l >= (uint64_t{1} << 60)) continue;  // v1 says "no limit" with a huge number
    const uint64_t u = number_file(usage).value_or(0);
    return *l > u ? *l - u : 0;
  }
  return std::nullopt;
}

}  // namespace

std::optional<uint64_t> available_memory_bytes() {
  {
    std::lock_guard lock(budget_mutex);
    if (budget) return *budget;
  }
  std::optional<uint64_t> room = proc_field("/proc/meminfo", "MemAvailable");
  auto tighten = [&](std::optional<uint64_t> v) {
    if (v) room = room ? std::min(*room, *v) : *v;
  };
  tighten(cgroup_room());
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    const uint64_t used = proc_field("/proc/self/status", "VmSize").value_or(0);
    tighten(as.rlim_cur > used ? as.rlim_cur - used : 0);
  }
  return room;
}

void set_memory_budget(std::optional<uint64_t> bytes) {
  std::lock_guard lock(budget_mutex);
  budget = bytes;
}

uint64_t parse_memory_size(const std::string& text, const std::string& option) {
  const auto bad = [&] {
    return usage_error(option, fmt::format("'{}' is not a memory size; expected a number of bytes with an optional unit "
                                           "k, M, G or T (binary), e.g. 16G or 512M; 0 turns the check off", text));
  };
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw bad();
  }
  std::string unit = text.substr(used);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b') && unit.size() == 2) unit.pop_back();
  double scale = 1;
  if (unit.empty()) scale = 1;
  else if (unit.size() == 1) {
    switch (std::tolower(static_cast<unsigned char>(unit[0]))) {
      case 'k': scale = 1024.0; break;
      case 'm': scale = 1024.0 * 1024; break;
      case 'g': scale = 1024.0 * 1024 * 1024; break;
      case 't': scale = 1024.0 * 1024 * 1024 * 1024; break;
      default: throw bad();
    }
  } else {
    throw bad();
  }
  if (!std::isfinite(v) || v < 0 || v * scale > 1.8e19) throw bad();
  return static_cast<uint64_t>(std::llround(v * scale));
}

std::string format_bytes(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1024 && u < 5) bytes /= 1024, ++u;
  return u == 0 ? fmt::format("{:.0f} bytes", bytes) : fmt::format("{:.1f} {}", bytes, units[u]);
}

void check_memory(const std::string& path, const std::array<int64_t, 3>& size, double bytes_per_voxel, const std::string& what) {
  {
    std::lock_guard lock(budget_mutex);
    if (budget && *budget == 0) return;  // --max-memory 0: no check
  }
  const std::optional<uint64_t> room = available_memory_bytes();
  if (!room) return;  // nothing to compare with
  const double need = static_cast<double>(size[0]) * static_cast<double>(size[1]) * static_cast<double>(size[2]) * bytes_per_voxel;
  if (need <= static_cast<double>(*room)) return;
  throw runtime_error(path, fmt::format("{} needs about {} ({}x{}x{} voxels x {:g} bytes), {} is available; use a smaller "
                                        "volume (crop or downsample it), or --max-memory SIZE to plan for more",
                                        what, format_bytes(need), size[0], size[1], size[2], bytes_per_voxel,
                                        format_bytes(static_cast<double>(*room))));
}

}  // namespace stenomap
