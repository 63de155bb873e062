#include "framework/util/folder_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "framework/util/error.h"

namespace stenomap {
namespace {

// The pid recorded in a lock file, 0 when unreadable.
long holder(const std::string& path) {
  std::ifstream in(path);
  long pid = 0;
  in >> pid;
  return in ? pid : 0;
}

bool alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

FolderLock::FolderLock(const std::string& dir) : path_((std::filesystem::path(dir) / ".stenomap.lock").string()) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(path_.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
    if (fd >= 0) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      const bool ok = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
      ::close(fd);
      if (!ok) {
        ::unlink(path_.c_str());
        throw runtime_error(path_, "cannot write the lock file");
      }
      return;
    }
    if (errno != EEXIST) throw runtime_error(path_, fmt::format("cannot create the lock file: {}", std::strerror(errno)));
    const long pid = holder(path_);
    if (alive(pid))
      throw runtime_error(dir, fmt::format("another stenomap (pid {}) is writing this folder; wait for it to end or "
                                           "choose another -o folder",
                                           pid));
    ::unlink(path_.c_str());  // stale: its process is gone
  }
  throw runtime_error(path_, "could not take over a stale lock file");
}

FolderLock::~FolderLock() {
  if (holder(path_) == ::getpid()) ::unlink(path_.c_str());
}

}  // namespace stenomap
