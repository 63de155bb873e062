#include "framework/render/egl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/format.h>

#include <cstring>
#include <vector>

#include "framework/util/error.h"

namespace stenomap::render {
namespace {

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + n, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

[[noreturn]] void fail(const std::string& why) { throw runtime_error(kGlUnavailable, why); }

// A display on a hardware EGL device, or EGL_NO_DISPLAY.
EGLDisplay hardware_display(const char* client_extensions) {
  if (!has_extension(client_extensions, "EGL_EXT_device_enumeration") ||
      !has_extension(client_extensions, "EGL_EXT_platform_device"))
    return EGL_NO_DISPLAY;
  EGLint count = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(count);
  eglQueryDevicesEXT(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices) {
    const char* ext = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
    if (has_extension(ext, "EGL_MESA_device_software")) continue;
    EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  }
  return EGL_NO_DISPLAY;
}

EGLDisplay open_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client) fail("no EGL client extensions (is libEGL with Mesa installed? libegl-mesa0)");
  EGLDisplay d = hardware_display(client);
  if (d != EGL_NO_DISPLAY) return d;
  if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
    fail("neither a GPU EGL device nor Mesa's surfaceless platform is available");
  d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, nullptr, nullptr)) fail("could not initialise the surfaceless EGL display");
  return d;
}

}  // namespace

bool egl_gpu_device_present() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_device_enumeration")) return false;
  EGLint count = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return false;
  std::vector<EGLDeviceEXT> devices(count);
  eglQueryDevicesEXT(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices)
    if (!has_extension(eglQueryDeviceStringEXT(device, EGL_EXTENSIONS), "EGL_MESA_device_software")) return true;
  return false;
}

EglContext::EglContext() {
  EGLDisplay d = open_display();
  display_ = d;
  if (!has_extension(eglQueryString(d, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
    fail("the EGL display does not support surfaceless contexts (EGL_KHR_surfaceless_context)");
  if (!eglBindAPI(EGL_OPENGL_API)) fail("the EGL display does not offer desktop OpenGL");
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig(d, config_attributes, &config, 1, &n) || n < 1) fail("no EGL config for desktop OpenGL");
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, context_attributes);
  if (c == EGL_NO_CONTEXT) fail("could not create an OpenGL 4.5 core context (the driver offers less than 4.5)");
  context_ = c;
  make_current();
  if (epoxy_gl_version() < 45) fail(fmt::format("OpenGL 4.5 is required, the driver offers {}", epoxy_gl_version() / 10.0));
}

// The display stays initialised: EGL displays are shared per process, and terminating
// one would destroy the contexts of every other EglContext alive.
EglContext::~EglContext() {
  EGLDisplay d = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(d, static_cast<EGLContext>(context_));
}

void EglContext::make_current() {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_)))
    fail("could not make the OpenGL context current");
}

void EglContext::release_current() {
  eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

std::string EglContext::renderer() const {
  return fmt::format("OpenGL {}, {}", reinterpret_cast<const char*>(glGetString(GL_VERSION)),
                     reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
}

}  // namespace stenomap::render
