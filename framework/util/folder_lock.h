#pragma once
// One writer per output folder: `stenomap sweep` holds <dir>/.stenomap.lock (its pid)
// while it writes, so a second sweep into the same folder is refused in one line instead
// of interleaving rows. A lock whose process is gone (a killed run) is taken over.
#include <string>

namespace stenomap {

class FolderLock {
 public:
  // Throws a runtime_error naming the folder and the holder's pid when a live process
  // holds it.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace stenomap
