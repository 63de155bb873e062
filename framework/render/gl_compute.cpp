#include "framework/render/gl_compute.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <map>

#include "framework/render/egl_context.h"
#include "framework/util/error.h"

namespace stenomap::render {

unsigned compile_shader(unsigned type, const std::string& source) {
  GLuint s = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw runtime_error("OpenGL shader", fmt::format("compilation failed: {}", std::strtok(log, "\n")));
  }
  return s;
}

GlBuffer::GlBuffer(size_t bytes) : bytes_(bytes) {
  glCreateBuffers(1, &id_);
  glNamedBufferStorage(id_, static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
  if (glGetError() != GL_NO_ERROR)
    throw runtime_error("OpenGL buffer", fmt::format("could not allocate {:.0f} MB of GPU memory", bytes / 1e6));
}

GlBuffer::~GlBuffer() { glDeleteBuffers(1, &id_); }

void GlBuffer::upload(size_t offset, const void* data, size_t bytes) {
  glNamedBufferSubData(id_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void GlBuffer::download(size_t offset, void* data, size_t bytes) const {
  glGetNamedBufferSubData(id_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void GlBuffer::bind(unsigned binding) const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, id_); }

struct GlCompute::State {
  EglContext context;
  std::map<std::string, GLuint> programs;
};

GlCompute::GlCompute() : state_(std::make_unique<State>()) {
  // The creating thread leaves the context free for whichever thread locks it next.
  state_->context.release_current();
}

GlCompute::~GlCompute() = default;

// Created on first use and kept for the life of the process (never destroyed: tearing
// an EGL context down during static destruction races the driver's own teardown). A
// failed creation is retried by the next caller.
GlCompute& GlCompute::shared() {
  static std::mutex creation;
  static GlCompute* instance = nullptr;
  std::lock_guard<std::mutex> guard(creation);
  if (!instance) instance = new GlCompute();
  return *instance;
}

GlCompute::Lease GlCompute::lock() {
  std::unique_lock<std::mutex> l(mutex_);
  state_->context.make_current();
  return Lease(this, std::move(l));
}

void GlCompute::Lease::Release::operator()(GlCompute* gl) const { gl->state_->context.release_current(); }

GlCompute::Lease::~Lease() = default;

unsigned GlCompute::program(const std::string& source) {
  auto it = state_->programs.find(source);
  if (it != state_->programs.end()) return it->second;
  GLuint shader = compile_shader(GL_COMPUTE_SHADER, source);
  GLuint p = glCreateProgram();
  glAttachShader(p, shader);
  glLinkProgram(p);
  glDeleteShader(shader);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    throw runtime_error("OpenGL compute program", fmt::format("linking failed: {}", std::strtok(log, "\n")));
  }
  state_->programs.emplace(source, p);
  return p;
}

void GlCompute::dispatch(unsigned gx, unsigned gy, unsigned gz) {
  glDispatchCompute(gx, gy, gz);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    throw runtime_error("OpenGL compute", fmt::format("dispatch of {}x{}x{} groups failed (GL error 0x{:x})", gx, gy, gz, e));
}

void GlCompute::dispatch_flat(int64_t n, int64_t group) {
  const int64_t groups = (n + group - 1) / group, gx = std::min<int64_t>(groups, 65535);
  dispatch(static_cast<unsigned>(gx), static_cast<unsigned>((groups + gx - 1) / gx));
}

std::string GlCompute::renderer() { return state_->context.renderer(); }

bool GlCompute::is_software() {
  const std::string r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return r.find("llvmpipe") != std::string::npos || r.find("softpipe") != std::string::npos;
}

bool gl_gpu_available() {
  if (!egl_gpu_device_present()) return false;  // no context made on machines without a GPU
  try {
    GlCompute& gl = GlCompute::shared();
    auto held = gl.lock();
    return !gl.is_software();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace stenomap::render
