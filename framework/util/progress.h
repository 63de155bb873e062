#pragma once
// Progress of long steps on stderr: a bar when stderr is a terminal, plain periodic
// lines otherwise (logs, CI), nothing at all with --quiet.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace stenomap {

class Progress {
 public:
  Progress(std::string label, int64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(int64_t n = 1);  // thread-safe
  void finish();

  static void set_quiet(bool quiet);
  static bool quiet();
  // Where progress goes instead of stderr (the Python module's callbacks): called with
  // the label, the steps done and the total, at most every 100 ms and once at the end;
  // from any thread. An empty function restores stderr.
  using Sink = std::function<void(const std::string& label, int64_t done, int64_t total)>;
  static void set_sink(Sink sink);

 private:
  void draw(int64_t done, bool final);
  std::string label_;
  int64_t total_;
  std::atomic<int64_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_;
  bool tty_, finished_ = false;
  int last_percent_ = -1;
};

}  // namespace stenomap
