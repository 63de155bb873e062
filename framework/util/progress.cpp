#include "framework/util/progress.h"

#include <unistd.h>

#include <cstdio>

namespace stenomap {

namespace {
std::atomic<bool> g_quiet{false};
std::mutex g_sink_mutex;
Progress::Sink g_sink;
std::atomic<bool> g_has_sink{false};  // so that advance() takes no lock without a sink

Progress::Sink current_sink() {
  if (!g_has_sink) return {};
  std::lock_guard lock(g_sink_mutex);
  return g_sink;
}
}  // namespace

void Progress::set_quiet(bool quiet) { g_quiet = quiet; }
void Progress::set_sink(Sink sink) {
  std::lock_guard lock(g_sink_mutex);
  g_sink = std::move(sink);
  g_has_sink = static_cast<bool>(g_sink);
}
bool Progress::quiet() { return g_quiet; }

Progress::Progress(std::string label, int64_t total)
    : label_(std::move(label)), total_(total > 0 ? total : 1),
      start_(std::chrono::steady_clock::now()), last_(start_), tty_(::isatty(2) == 1) {}

Progress::~Progress() { finish(); }

void Progress::advance(int64_t n) {
  int64_t done = done_ += n;
  if (const Sink sink = current_sink()) {
    auto now = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    lock.unlock();
    sink(label_, done, total_);
    return;
  }
  if (g_quiet) return;
  auto now = std::chrono::steady_clock::now();
  auto min_gap = tty_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000);
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || now - last_ < min_gap) return;
  last_ = now;
  draw(done, false);
}

void Progress::finish() {
  std::unique_lock lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (const Sink sink = current_sink()) {
    lock.unlock();
    sink(label_, total_, total_);
    return;
  }
  if (g_quiet) return;
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Short steps print nothing in logs; a terminal always closes its bar line.
  if (tty_ && last_percent_ >= 0) {
    draw(total_, true);
  } else if (!tty_ && secs >= 5.0) {
    std::fprintf(stderr, "%s: done in %.1f s\n", label_.c_str(), secs);
  }
}

void Progress::draw(int64_t done, bool final) {
  int percent = static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total_));
  if (percent > 100) percent = 100;
  if (tty_) {
    int width = 30, filled = percent * width / 100;
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %3d%%%s", label_.c_str(), bar.c_str(), percent, final ? "\n" : "");
  } else if (percent != last_percent_) {
    std::fprintf(stderr, "%s: %d%%\n", label_.c_str(), percent);
  }
  last_percent_ = percent;
}

}  // namespace stenomap
