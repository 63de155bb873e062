#include "framework/util/atomic_file.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>

#include "framework/util/error.h"

namespace fs = std::filesystem;

namespace stenomap {

std::string full_extension(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  for (const char* dbl : {".nii.gz", ".tar.gz"}) {
    std::string d = dbl;
    if (lower.size() > d.size() && lower.compare(lower.size() - d.size(), d.size(), d) == 0) return d;
  }
  auto pos = lower.rfind('.');
  if (pos == std::string::npos || pos == 0) return "";
  return lower.substr(pos);
}

std::string temporary_sibling(const std::string& target) {
  static std::atomic<int> counter{0};
  fs::path p(target);
  std::string ext = full_extension(target);
  std::string name = p.filename().string();
  std::string stem = name.substr(0, name.size() - ext.size());
  std::string tmp = "." + stem + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ext;
  return (p.parent_path() / tmp).string();
}

void ensure_directory(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw runtime_error(dir, "cannot create output folder (" + ec.message() + ")");
}

void write_atomically(const std::string& target, const std::function<void(const std::string&)>& write) {
  if (fs::is_directory(target)) throw runtime_error(target, "output path is a directory, expected a file name");
  fs::path parent = fs::path(target).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw runtime_error(target, "output folder " + parent.string() + " does not exist");
  std::string tmp = temporary_sibling(target);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw runtime_error(target, "cannot move the finished file into place");
  }
}

void write_text_atomically(const std::string& target, const std::string& text) {
  write_atomically(target, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw runtime_error(target, "write failed (disk full or no permission?)");
  });
}

}  // namespace stenomap
