#pragma once
// Filesystem queries that answer false instead of throwing. std::filesystem's one-argument
// forms throw filesystem_error where the path cannot be examined at all (a name longer
// than the system allows, a loop of links, a folder without search permission); the
// callers here only ask "is there such a file?", and the open that follows names the file
// in its own one-line error (docs/reliability.md).
#include <filesystem>
#include <system_error>

namespace stenomap {

inline bool path_exists(const std::filesystem::path& p) noexcept {
  std::error_code ec;
  return std::filesystem::exists(p, ec) && !ec;
}

inline bool is_directory_path(const std::filesystem::path& p) noexcept {
  std::error_code ec;
  return std::filesystem::is_directory(p, ec) && !ec;
}

inline bool is_regular_file_path(const std::filesystem::path& p) noexcept {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && !ec;
}

}  // namespace stenomap
