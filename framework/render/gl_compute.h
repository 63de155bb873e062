#pragma once
// OpenGL 4.5 compute on the headless EGL context: one process-wide context for compute
// work (a GPU's when EGL finds one, Mesa's llvmpipe otherwise), compute programs
// compiled once per source, and shader storage buffers. Callers hold the lock for the
// whole of their work: GL contexts are current on one thread at a time.
//
// Compute kernels live with the method they compute (methods/hessian/gl_hessian_eigen);
// this file knows no method.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace stenomap::render {

// A GL shader object compiled from `source`, or a runtime error naming the first line
// of the compiler's log. `type` is a GLenum (GL_COMPUTE_SHADER, GL_FRAGMENT_SHADER, ...).
unsigned compile_shader(unsigned type, const std::string& source);

// A shader storage buffer of `bytes` bytes (GPU memory), freed with the object.
class GlBuffer {
 public:
  explicit GlBuffer(size_t bytes);
  ~GlBuffer();
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;

  void upload(size_t offset, const void* data, size_t bytes);
  void download(size_t offset, void* data, size_t bytes) const;
  void bind(unsigned binding) const;  // to layout(std430, binding = N)
  size_t bytes() const { return bytes_; }

 private:
  unsigned id_ = 0;
  size_t bytes_ = 0;
};

class GlCompute {
 public:
  // The shared context, created on first use; a runtime error (subject kGlUnavailable)
  // when there is no EGL or no OpenGL 4.5 here.
  static GlCompute& shared();

  // The context, current on this thread for the life of the lease: one thread at a
  // time, and released (current on none) before the next thread takes it.
  class Lease {
   public:
    Lease(Lease&&) = default;
    ~Lease();

   private:
    friend class GlCompute;
    Lease(GlCompute* owner, std::unique_lock<std::mutex> lock) : lock_(std::move(lock)), owner_(owner) {}
    struct Release {
      void operator()(GlCompute* gl) const;
    };
    // Destroyed in reverse order: the context is let go (owner_) before the mutex.
    std::unique_lock<std::mutex> lock_;
    std::unique_ptr<GlCompute, Release> owner_;
  };
  Lease lock();

  // The linked compute program of `source` (compiled on first use, then cached).
  unsigned program(const std::string& source);
  // Runs `program` (already in use with its uniforms set) over groups, then waits until
  // its buffer writes are visible to the next dispatch and to downloads.
  void dispatch(unsigned groups_x, unsigned groups_y = 1, unsigned groups_z = 1);
  // Runs it over n invocations in groups of `group` (its local_size_x), as a 2-D grid of
  // at most 65535 groups along x; the shader's flat index is
  //   gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x + gl_GlobalInvocationID.x
  // and it returns when that is >= n.
  void dispatch_flat(int64_t n, int64_t group);

  std::string renderer();
  bool is_software();  // llvmpipe or softpipe: no GPU

  ~GlCompute();

 private:
  GlCompute();
  struct State;
  std::unique_ptr<State> state_;
  std::mutex mutex_;
};

// Whether a GPU (not Mesa's software rasteriser) offers OpenGL 4.5 through EGL here;
// false, not an error, when there is no EGL at all.
bool gl_gpu_available();

}  // namespace stenomap::render
