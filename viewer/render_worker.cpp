#include "viewer/render_worker.h"

#include <chrono>

#include "framework/util/error.h"

namespace stenomap::viewer {

RenderWorker::RenderWorker(render::Backend backend, std::function<void()> on_frame) : on_frame_(std::move(on_frame)) {
  thread_ = std::thread([this, backend] { run(backend); });
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [this] { return ready_; });
  if (!start_error_.empty()) {
    lock.unlock();
    thread_.join();
    throw runtime_error("stenomap view", start_error_);
  }
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RenderWorker::request(RenderRequest r) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(r);
  }
  wake_.notify_all();
}

std::optional<RenderedFrame> RenderWorker::take() {
  std::lock_guard lock(mutex_);
  std::optional<RenderedFrame> f = std::move(done_);
  done_.reset();
  return f;
}

bool RenderWorker::idle() const {
  std::lock_guard lock(mutex_);
  return !busy_ && !pending_;
}

std::string RenderWorker::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

std::string RenderWorker::describe() const {
  std::lock_guard lock(mutex_);
  return describe_;
}

void RenderWorker::run(render::Backend backend) {
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = render::make_renderer(backend);
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    start_error_ = e.what();
    ready_ = true;
    wake_.notify_all();
    return;
  }
  {
    std::lock_guard lock(mutex_);
    describe_ = renderer->describe();
    ready_ = true;
  }
  wake_.notify_all();
  uint64_t loaded = 0;
  for (;;) {
    RenderRequest r;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || pending_; });
      if (stop_) return;
      r = std::move(*pending_);
      pending_.reset();
      busy_ = true;
    }
    RenderedFrame frame;
    std::string failure;
    auto t0 = std::chrono::steady_clock::now();
    try {
      if (r.scene_version != loaded) {
        renderer->load(*r.scene);
        loaded = r.scene_version;
      }
      frame.image = renderer->render(r.view);
      frame.key = r.key;
    } catch (const std::exception& e) {
      failure = e.what();
      loaded = 0;
    }
    frame.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
      error_ = failure;
      if (failure.empty()) done_ = std::move(frame);
    }
    if (on_frame_) on_frame_();
  }
}

}  // namespace stenomap::viewer
