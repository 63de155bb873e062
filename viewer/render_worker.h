#pragma once
// The ray caster of `stenomap render` on a thread of its own, so that the window stays
// responsive while llvmpipe renders. The renderer (and, for the GL backend, its headless
// EGL context) lives on that thread. A request replaces any request not yet started;
// the newest finished frame is taken by the UI thread.
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "framework/render/renderer.h"

namespace stenomap::viewer {

struct RenderRequest {
  std::shared_ptr<const render::RenderScene> scene;
  uint64_t scene_version = 0;  // the scene is loaded again only when this changes
  render::ViewSettings view;
  std::string key;             // what the frame shows, for the caller to compare
};

struct RenderedFrame {
  render::Image image;
  std::string key;
  double seconds = 0;
};

class RenderWorker {
 public:
  // Creates the renderer on the worker thread; its error (e.g. no OpenGL 4.5) is rethrown here.
  // `on_frame` is called on the worker thread after each frame (to wake the UI loop).
  explicit RenderWorker(render::Backend backend, std::function<void()> on_frame = {});
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  void request(RenderRequest r);
  std::optional<RenderedFrame> take();
  bool idle() const;                  // nothing pending and nothing rendering
  std::string error() const;          // the last failure, "" after a frame succeeded
  std::string describe() const;

 private:
  void run(render::Backend backend);

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<RenderRequest> pending_;
  std::optional<RenderedFrame> done_;
  bool busy_ = false, stop_ = false, ready_ = false;
  std::string error_, describe_, start_error_;
  std::function<void()> on_frame_;
  std::thread thread_;
};

}  // namespace stenomap::viewer
