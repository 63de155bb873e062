#include "framework/render/gl_gaussian_blur.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <vector>

#include "framework/render/gl_compute.h"
#include "framework/util/error.h"
#include "framework/volume/gaussian_blur.h"

namespace stenomap::render {

namespace {

constexpr int64_t kGroup = 256;

// One 1-D pass along `axis` over nz_out slices of the slab: dst[i] = sum_j k[j] src[i + (j - r) e_axis],
// x and y clamped to the volume, z read at z_offset + z + j - r (the halo holds the
// replicated border). Taps k[0..2r] at taps[tap0 ..].
const char* const kPass = R"(#version 450 core
layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Taps { float taps[]; };
layout(std430, binding = 1) readonly buffer Src { float src[]; };
layout(std430, binding = 2) writeonly buffer Dst { float dst[]; };
uniform int nx, ny, nz_out, axis, radius, tap0, z_offset;
void main() {
  int slice = nx * ny;
  int i = int(gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x + gl_GlobalInvocationID.x);
  if (i >= slice * nz_out) return;
  int z = i / slice, y = (i - z * slice) / nx, x = i - z * slice - y * nx;
  float acc = 0.0;
  for (int j = 0; j <= 2 * radius; ++j) {
    int t = j - radius, at;
    if (axis == 0) at = (z + z_offset) * slice + y * nx + clamp(x + t, 0, nx - 1);
    else if (axis == 1) at = (z + z_offset) * slice + clamp(y + t, 0, ny - 1) * nx + x;
    else at = (z + z_offset + t) * slice + y * nx + x;
    acc = j == 0 ? taps[tap0] * src[at] : acc + taps[tap0 + j] * src[at];
  }
  dst[i] = acc;
}
)";

}  // namespace

void gl_gaussian_blur(Volume<float>& v, double sigma_mm, int64_t gpu_bytes) {
  if (sigma_mm <= 0 || v.empty()) return;
  const Geometry& g = v.geometry();
  std::array<std::vector<float>, 3> k;
  for (int a = 0; a < 3; ++a) k[a] = gaussian_kernel(sigma_mm / g.spacing[a]);
  const int64_t nx = v.nx(), ny = v.ny(), nz = v.nz(), slice = nx * ny;
  const int64_t rz = static_cast<int64_t>(k[2].size() / 2);
  // Per slab: input with halo, then two scratch fields of the same size.
  const int64_t budget = gpu_bytes > 0 ? gpu_bytes : int64_t(512) << 20;
  int64_t slab = budget / (3 * slice * 4) - 2 * rz;
  if (slab < 1)
    throw runtime_error("GL Gaussian blur", fmt::format("one {}x{} slice with its {}-slice halo needs more than the GPU budget of {:.3g} MB",
                                                        nx, ny, 2 * rz, budget / 1e6));
  slab = std::min({slab, nz, int64_t(INT32_MAX) / slice - 2 * rz});
  std::vector<float> taps;
  std::array<int, 3> tap0{};
  for (int a = 0; a < 3; ++a) tap0[a] = static_cast<int>(taps.size()), taps.insert(taps.end(), k[a].begin(), k[a].end());

  GlCompute& gl = GlCompute::shared();
  auto held = gl.lock();
  const unsigned program = gl.program(kPass);
  const int64_t in_max = slab + 2 * rz;
  GlBuffer tap_buffer(taps.size() * 4), a(static_cast<size_t>(in_max * slice * 4)), b(static_cast<size_t>(in_max * slice * 4));
  tap_buffer.upload(0, taps.data(), taps.size() * 4);
  tap_buffer.bind(0);
  glUseProgram(program);
  glUniform1i(glGetUniformLocation(program, "nx"), static_cast<GLint>(nx));
  glUniform1i(glGetUniformLocation(program, "ny"), static_cast<GLint>(ny));
  auto pass = [&](const GlBuffer& src, const GlBuffer& dst, int axis, int64_t nz_out, int64_t z_offset) {
    src.bind(1), dst.bind(2);
    glUniform1i(glGetUniformLocation(program, "nz_out"), static_cast<GLint>(nz_out));
    glUniform1i(glGetUniformLocation(program, "axis"), axis);
    glUniform1i(glGetUniformLocation(program, "radius"), static_cast<GLint>(k[axis].size() / 2));
    glUniform1i(glGetUniformLocation(program, "tap0"), tap0[axis]);
    glUniform1i(glGetUniformLocation(program, "z_offset"), static_cast<GLint>(z_offset));
    gl.dispatch_flat(nz_out * slice, kGroup);
  };
  // Slabs read their halo from the input, so the result goes to a volume of its own (as
  // the CPU blur's scratch volume).
  Volume<float> result = v.like<float>();
  std::vector<float> host(static_cast<size_t>(in_max * slice));
  for (int64_t z0 = 0; z0 < nz; z0 += slab) {
    const int64_t z1 = std::min(nz, z0 + slab), n_in = z1 - z0 + 2 * rz;
    for (int64_t z = z0 - rz; z < z1 + rz; ++z) {
      const float* from = v.data() + std::clamp<int64_t>(z, 0, nz - 1) * slice;
      std::copy(from, from + slice, host.data() + (z - (z0 - rz)) * slice);
    }
    a.upload(0, host.data(), static_cast<size_t>(n_in * slice * 4));
    pass(a, b, 0, n_in, 0);         // x over the slab and its halo
    pass(b, a, 1, n_in, 0);         // y
    pass(a, b, 2, z1 - z0, rz);     // z over the output slices
    b.download(0, result.data() + z0 * slice, static_cast<size_t>((z1 - z0) * slice * 4));
  }
  glUseProgram(0);
  v = std::move(result);
}

}  // namespace stenomap::render
