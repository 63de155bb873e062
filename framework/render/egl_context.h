#pragma once
// A headless OpenGL 4.5 core context through EGL, with no window and no surface
// (EGL_KHR_surfaceless_context): rendering goes into framebuffer objects. The display
// is a hardware EGL device when there is one (EGL_EXT_platform_device), otherwise
// Mesa's surfaceless platform (llvmpipe without a GPU). No X display is used.
// GL entry points come from libepoxy.
#include <string>

namespace stenomap::render {

// The subject of every error that says OpenGL or EGL cannot be had here: callers that may
// fall back to the CPU ray caster test for it, and let every other error surface.
inline constexpr const char* kGlUnavailable = "OpenGL (EGL, headless)";

// Whether EGL lists a hardware device (not Mesa's software one); opens no display and
// creates no context, so it costs far less than an EglContext.
bool egl_gpu_device_present();

class EglContext {
 public:
  // A runtime error with one clear line when there is no EGL or no OpenGL 4.5.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current();
  void release_current();  // current on no thread (so that another thread may make it current)
  std::string renderer() const;  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace stenomap::render
