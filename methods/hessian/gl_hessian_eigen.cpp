#include "methods/hessian/gl_hessian_eigen.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "framework/render/gl_compute.h"
#include "framework/util/error.h"
#include "methods/hessian/gaussian_kernels.h"

namespace stenomap {

namespace {

constexpr unsigned kGroup = 256;  // invocations per work group, along the flattened voxel index

// Shared by every pass: the slab's sizes and the kernels' taps, taps[k * (2r+1) + t + r]
// for kernel k = 0..11: z orders 0-2, y orders 0-2, then the six components' scaled x
// kernels (xx, yy, zz, xy, xz, yz).
const char* const kHeader = R"(#version 450 core
layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Taps { float taps[]; };
uniform int nx, ny, nz_out, radius;  // nz_out slices are computed (the eigen range)
float tap(int k, int t) { return taps[k * (2 * radius + 1) + t + radius]; }
// Dispatches are 2-D (at most 65535 groups per dimension): the flattened voxel index.
int voxel_index() { return int(gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x + gl_GlobalInvocationID.x); }
)";

// Pass z: input slab (nz_out + 2r slices, halo replicated) -> s0, s1, s2.
const char* const kPassZ = R"(
layout(std430, binding = 1) readonly buffer In { float src[]; };
layout(std430, binding = 2) writeonly buffer Z { float zf[]; };
void main() {
  int slice = nx * ny, n = slice * nz_out;
  int i = voxel_index();
  if (i >= n) return;
  int z = i / slice, xy = i - z * slice;
  int c = (z + radius) * slice + xy;
  float s0 = tap(0, 0) * src[c], s1 = tap(1, 0) * src[c], s2 = tap(2, 0) * src[c];
  for (int t = 1; t <= radius; ++t) {
    float a = src[c + t * slice], b = src[c - t * slice];
    s0 += tap(0, t) * (a + b);
    s1 += tap(1, t) * (a - b);
    s2 += tap(2, t) * (a + b);
  }
  zf[i] = s0; zf[n + i] = s1; zf[2 * n + i] = s2;
}
)";

// Pass y: s0, s1, s2 -> (y order, z order) 00, 10, 20, 01, 11, 02; rows clamped.
const char* const kPassY = R"(
layout(std430, binding = 2) readonly buffer Z { float zf[]; };
layout(std430, binding = 3) writeonly buffer Y { float yf[]; };
void main() {
  int slice = nx * ny, n = slice * nz_out;
  int i = voxel_index();
  if (i >= n) return;
  int z = i / slice, y = (i - z * slice) / nx, x = i - z * slice - y * nx;
  int base = z * slice + x;
  float a[6];
  float c0 = zf[i], c1 = zf[n + i], c2 = zf[2 * n + i];
  a[0] = tap(3, 0) * c0; a[1] = tap(4, 0) * c0; a[2] = tap(5, 0) * c0;
  a[3] = tap(3, 0) * c1; a[4] = tap(4, 0) * c1; a[5] = tap(3, 0) * c2;
  for (int t = 1; t <= radius; ++t) {
    int p = base + min(y + t, ny - 1) * nx, m = base + max(y - t, 0) * nx;
    float s0 = zf[p] + zf[m], d0 = zf[p] - zf[m];
    float s1 = zf[n + p] + zf[n + m], d1 = zf[n + p] - zf[n + m];
    float s2 = zf[2 * n + p] + zf[2 * n + m];
    a[0] += tap(3, t) * s0; a[1] += tap(4, t) * d0; a[2] += tap(5, t) * s0;
    a[3] += tap(3, t) * s1; a[4] += tap(4, t) * d1; a[5] += tap(3, t) * s2;
  }
  for (int k = 0; k < 6; ++k) yf[k * n + i] = a[k];
}
)";

// Pass x: the six components (x kernels 6..11 on sources 00, 20, 02, 10, 01, 11), then
// the eigenvalues.
const char* const kPassX = R"(
layout(std430, binding = 3) readonly buffer Y { float yf[]; };
layout(std430, binding = 4) writeonly buffer L { float lf[]; };
const int kSource[6] = int[6](0, 2, 5, 1, 3, 4);
const bool kOdd[6] = bool[6](false, false, false, true, true, false);

// l1 >= l2 >= l3 of [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]] (see the header).
void eigenvalues(double xx, double yy, double zz, double xy, double xz, double yz, out double l1, out double l2, out double l3) {
  double q = (xx + yy + zz) / 3.0;
  double a = xx - q, b = yy - q, c = zz - q;
  double off = xy * xy + xz * xz + yz * yz;
  double p = sqrt(max((a * a + b * b + c * c + 2.0 * off) / 6.0, 1e-300lf));
  double inv = 1.0 / p;
  double ba = a * inv, bb = b * inv, bc = c * inv, bxy = xy * inv, bxz = xz * inv, byz = yz * inv;
  double r = clamp(0.5 * (ba * (bb * bc - byz * byz) - bxy * (bxy * bc - byz * bxz) + bxz * (bxy * byz - bb * bxz)), -1.0, 1.0);
  // B = (A - qI)/p has eigenvalues beta with beta^3 - 3 beta - 2r = 0, beta_k = 2 cos(phi + 2 pi k / 3).
  float phi = acos(float(r)) / 3.0;
  double beta = double(2.0 * cos(r >= 0.0 ? phi : phi + 2.0943951));  // |beta| in [sqrt 3, 2]
  for (int k = 0; k < 2; ++k) beta -= (beta * beta * beta - 3.0 * beta - 2.0 * r) / (3.0 * beta * beta - 3.0);
  beta = clamp(beta, -2.0, 2.0);
  // The other two: sum -beta, product beta^2 - 3.
  double d = sqrt(max(3.0 * (2.0 - beta) * (2.0 + beta), 0.0));
  double u = 0.5 * (-beta + d), v = 0.5 * (-beta - d);
  if (r >= 0.0) { l1 = q + p * beta; l2 = q + p * u; l3 = q + p * v; }
  else          { l1 = q + p * u;    l2 = q + p * v; l3 = q + p * beta; }
  l2 = clamp(l2, l3, l1);
}

void main() {
  int slice = nx * ny, n = slice * nz_out;
  int i = voxel_index();
  if (i >= n) return;
  int row = (i / nx) * nx, x = i - row;
  double h[6];
  for (int c = 0; c < 6; ++c) {
    int f = kSource[c] * n + row;
    float acc = tap(6 + c, 0) * yf[f + x];
    for (int t = 1; t <= radius; ++t) {
      float p = yf[f + min(x + t, nx - 1)], m = yf[f + max(x - t, 0)];
      acc += tap(6 + c, t) * (kOdd[c] ? p - m : p + m);
    }
    h[c] = double(acc);
  }
  double l1, l2, l3;
  eigenvalues(h[0], h[1], h[2], h[3], h[4], h[5], l1, l2, l3);
  lf[i] = float(l1); lf[n + i] = float(l2); lf[2 * n + i] = float(l3);
}
)";

// Pass g: |grad l1| of the output slices [g0, g0 + nz_g) of the eigen range, central
// differences per voxel, one-sided at the volume's border (as lambda1_gradient on the CPU).
const char* const kPassG = R"(
layout(std430, binding = 4) readonly buffer L { float lf[]; };
layout(std430, binding = 5) writeonly buffer G { float gf[]; };
uniform int g0, nz_g, z_lo, z_hi;  // valid eigen slices [z_lo, z_hi] of the range
void main() {
  int slice = nx * ny;
  int i = voxel_index();
  if (i >= slice * nz_g) return;
  int zo = i / slice, xy = i - zo * slice, y = xy / nx, x = xy - y * nx;
  int z = g0 + zo;
  int zm = max(z_lo, z - 1), zp = min(z_hi, z + 1);
  int ym = max(0, y - 1), yp = min(ny - 1, y + 1), xm = max(0, x - 1), xp = min(nx - 1, x + 1);
  float dx = (lf[z * slice + y * nx + xp] - lf[z * slice + y * nx + xm]) / float(max(1, xp - xm));
  float dy = (lf[z * slice + yp * nx + x] - lf[z * slice + ym * nx + x]) / float(max(1, yp - ym));
  float dz = zp > zm ? (lf[zp * slice + xy] - lf[zm * slice + xy]) / float(zp - zm) : 0.0;
  gf[i] = sqrt(dx * dx + dy * dy + dz * dz);
}
)";

// Pass m: a per-voxel measure of the output slices [m0, m0 + nz_m) of the eigen range
// (and of G_l1 when has_g); the measure's GLSL is inserted before main.
const char* const kPassMHead = R"(
layout(std430, binding = 4) readonly buffer L { float lf[]; };
layout(std430, binding = 5) readonly buffer G { float gf[]; };
layout(std430, binding = 6) writeonly buffer M { float mf[]; };
uniform int m0, nz_m, has_g;
)";
const char* const kPassMMain = R"(
void main() {
  int slice = nx * ny, n = slice * nz_out;
  int i = voxel_index();
  if (i >= slice * nz_m) return;
  int j = m0 * slice + i;
  mf[i] = voxel_measure(lf[j], lf[n + j], lf[2 * n + j], has_g != 0 ? gf[i] : 0.0);
}
)";

inline int64_t clamp_index(int64_t i, int64_t n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }


// The engine, with the per-voxel measure or without it (measure null: eigen slabs).
void run_slabs(const Geometry& grid, const SliceProvider& input, const HessianOptions& opt, const GlVoxelMeasure* measure,
               const std::function<void(const EigenSlab&)>& eigen_consumer, const MeasureSlabConsumer& measure_consumer) {
  if (opt.window < 3 || opt.window % 2 == 0)
    throw usage_error("window", "must be an odd number of voxels >= 3, got " + std::to_string(opt.window));
  if (!(opt.sigma_mm > 0)) throw usage_error("sigma", "must be > 0 mm");
  if (opt.active && opt.gradient) throw usage_error("gradient", "an active mask cannot be combined with the eigenvalue gradient");
  const int64_t nx = grid.size[0], ny = grid.size[1], nz = grid.size[2];
  const int64_t slice = nx * ny;
  if (slice == 0 || nz == 0) return;
  const int r = opt.window / 2;

  // The kernels, as on the CPU: z and y orders 0-2, and the x kernels of the six
  // components times their physical scale.
  std::vector<float> taps;
  auto append = [&](const GaussianKernel& k, float scale) {
    for (float w : k.taps) taps.push_back(w * scale);
  };
  for (int axis : {2, 1})
    for (int order = 0; order < 3; ++order) append(gaussian_kernel(opt.sigma_mm / grid.spacing[axis], opt.window, order), 1.f);
  const double norm = (opt.scale_normalized ? opt.sigma_mm * opt.sigma_mm : 1.0) * opt.intensity_scale;
  const double sx = grid.spacing[0], sy = grid.spacing[1], sz = grid.spacing[2];
  const double scale[6] = {norm / (sx * sx), norm / (sy * sy), norm / (sz * sz), norm / (sx * sy), norm / (sx * sz), norm / (sy * sz)};
  const int order_x[6] = {2, 0, 0, 1, 1, 0};
  for (int c = 0; c < 6; ++c) append(gaussian_kernel(opt.sigma_mm / sx, opt.window, order_x[c]), static_cast<float>(scale[c]));

  // Slab size: floats per output slice on the GPU are 1 (input) + 3 + 6 + 3 (+ 1 for
  // the gradient), plus the 2r (+2) halo input slices per slab.
  const int64_t per_slice = (13 + (opt.gradient ? 1 : 0) + (measure ? 1 : 0)) * slice * 4;
  const int64_t budget = opt.gpu_bytes > 0 ? opt.gpu_bytes : int64_t(512) << 20;
  const int64_t halo = 2 * r + (opt.gradient ? 2 : 0);
  int64_t slab = budget / per_slice - halo;
  if (slab < 1)
    throw runtime_error("GL Hessian", fmt::format("a slab of one {}x{} slice with its {}-slice halo needs {:.0f} MB, more than the "
                                                  "GPU budget of {:.0f} MB (HessianOptions::gpu_bytes)",
                                                  nx, ny, halo, (1 + halo) * per_slice / 1e6, budget / 1e6));
  slab = std::min(slab, nz);
  if (slice * (slab + halo) * 6 > int64_t(INT32_MAX))
    slab = std::max<int64_t>(1, int64_t(INT32_MAX) / (6 * slice) - halo);  // GLSL indices are 32-bit

  // The active extent [lo, hi) of each row (z, y): outside it the values are zero, as
  // on the CPU.
  std::vector<std::pair<int64_t, int64_t>> extent;
  if (opt.active) {
    extent.assign(static_cast<size_t>(ny * nz), {0, 0});
    for (int64_t zy = 0; zy < ny * nz; ++zy) {
      const uint8_t* a = opt.active + static_cast<size_t>(zy * nx);
      int64_t lo = 0, hi = nx;
      while (lo < nx && !a[lo]) ++lo;
      while (hi > lo && !a[hi - 1]) --hi;
      extent[static_cast<size_t>(zy)] = lo < hi ? std::make_pair(lo, hi) : std::make_pair(int64_t(0), int64_t(0));
    }
  }

  render::GlCompute& gl = render::GlCompute::shared();
  auto held = gl.lock();
  const std::string header = kHeader;
  const unsigned pz = gl.program(header + kPassZ), py = gl.program(header + kPassY), px = gl.program(header + kPassX),
                 pg = gl.program(header + kPassG), pm = measure ? gl.program(header + kPassMHead + measure->glsl + kPassMMain) : 0;

  const int64_t e_max = slab + (opt.gradient ? 2 : 0), in_max = e_max + 2 * r;
  render::GlBuffer tap_buffer(taps.size() * 4), in_buffer(static_cast<size_t>(in_max * slice * 4)),
      z_buffer(static_cast<size_t>(3 * e_max * slice * 4)), y_buffer(static_cast<size_t>(6 * e_max * slice * 4)),
      l_buffer(static_cast<size_t>(3 * e_max * slice * 4)), g_buffer(static_cast<size_t>(std::max<int64_t>(1, opt.gradient ? slab * slice * 4 : 4)));
  render::GlBuffer m_buffer(static_cast<size_t>(measure ? slab * slice * 4 : 4));
  tap_buffer.upload(0, taps.data(), taps.size() * 4);
  tap_buffer.bind(0), in_buffer.bind(1), z_buffer.bind(2), y_buffer.bind(3), l_buffer.bind(4), g_buffer.bind(5), m_buffer.bind(6);

  auto set_sizes = [&](unsigned program, int64_t nz_out) {
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "nx"), static_cast<GLint>(nx));
    glUniform1i(glGetUniformLocation(program, "ny"), static_cast<GLint>(ny));
    glUniform1i(glGetUniformLocation(program, "nz_out"), static_cast<GLint>(nz_out));
    glUniform1i(glGetUniformLocation(program, "radius"), r);
  };

  std::vector<float> host_in(static_cast<size_t>(in_max * slice)), host_l, host_g, host_m;
  if (measure) host_m.resize(static_cast<size_t>(slab * slice));
  else host_l.resize(static_cast<size_t>(3 * e_max * slice));
  if (opt.gradient && !measure) host_g.resize(static_cast<size_t>(slab * slice));
  for (int64_t z0 = 0; z0 < nz; z0 += slab) {
    const int64_t z1 = std::min(nz, z0 + slab);
    const int64_t e0 = opt.gradient ? std::max<int64_t>(0, z0 - 1) : z0, e1 = opt.gradient ? std::min(nz, z1 + 1) : z1;
    const int64_t ne = e1 - e0, out_n = (z1 - z0) * slice;
    // Input slices e0 - r .. e1 + r, clamped (border replication), each loaded once.
    for (int64_t z = e0 - r; z < e1 + r; ++z) {
      float* dst = host_in.data() + static_cast<size_t>((z - (e0 - r)) * slice);
      const int64_t c = clamp_index(z, nz);
      if (c != z && z > e0 - r && clamp_index(z - 1, nz) == c)
        std::copy(dst - slice, dst, dst);
      else
        input(c, dst);
    }
    in_buffer.upload(0, host_in.data(), static_cast<size_t>((ne + 2 * r) * slice * 4));
    set_sizes(pz, ne), gl.dispatch_flat(ne * slice, kGroup);
    set_sizes(py, ne), gl.dispatch_flat(ne * slice, kGroup);
    set_sizes(px, ne), gl.dispatch_flat(ne * slice, kGroup);
    if (opt.gradient) {
      set_sizes(pg, ne);
      glUniform1i(glGetUniformLocation(pg, "g0"), static_cast<GLint>(z0 - e0));
      glUniform1i(glGetUniformLocation(pg, "nz_g"), static_cast<GLint>(z1 - z0));
      glUniform1i(glGetUniformLocation(pg, "z_lo"), 0);
      glUniform1i(glGetUniformLocation(pg, "z_hi"), static_cast<GLint>(ne - 1));
      gl.dispatch_flat(out_n, kGroup);
    }
    if (measure) {
      set_sizes(pm, ne);
      glUniform1i(glGetUniformLocation(pm, "m0"), static_cast<GLint>(z0 - e0));
      glUniform1i(glGetUniformLocation(pm, "nz_m"), static_cast<GLint>(z1 - z0));
      glUniform1i(glGetUniformLocation(pm, "has_g"), opt.gradient ? 1 : 0);
      for (const auto& [name, value] : measure->uniforms) {
        const GLint at = glGetUniformLocation(pm, name.c_str());
        if (at < 0) throw runtime_error("GL voxel measure", "the measure's GLSL declares no uniform float '" + name + "'");
        glUniform1f(at, value);
      }
      gl.dispatch_flat(out_n, kGroup);
      m_buffer.download(0, host_m.data(), static_cast<size_t>(out_n * 4));
      measure_consumer(z0, z1, host_m.data());
      continue;
    }
    const int64_t n = ne * slice, skip = (z0 - e0) * slice;
    l_buffer.download(0, host_l.data(), static_cast<size_t>(3 * n * 4));
    float* l[3] = {host_l.data() + skip, host_l.data() + n + skip, host_l.data() + 2 * n + skip};
    EigenSlab view{z0, z1, l[0], l[1], l[2], nullptr};
    if (opt.gradient) {
      g_buffer.download(0, host_g.data(), static_cast<size_t>(out_n * 4));
      view.g = host_g.data();
    }
    if (opt.active)
      for (int64_t z = z0; z < z1; ++z)
        for (int64_t y = 0; y < ny; ++y) {
          const auto [lo, hi] = extent[static_cast<size_t>(z * ny + y)];
          const size_t at = static_cast<size_t>((z - z0) * slice + y * nx);
          for (float* f : l) std::fill(f + at, f + at + lo, 0.f), std::fill(f + at + hi, f + at + nx, 0.f);
        }
    eigen_consumer(view);
  }
  glUseProgram(0);
}

}  // namespace

void gl_for_each_eigen_slab(const Geometry& grid, const SliceProvider& input, const HessianOptions& opt,
                            const std::function<void(const EigenSlab&)>& consumer) {
  run_slabs(grid, input, opt, nullptr, consumer, nullptr);
}

void gl_for_each_measure_slab(const Geometry& grid, const SliceProvider& input, const HessianOptions& opt,
                              const GlVoxelMeasure& measure, const MeasureSlabConsumer& consumer) {
  run_slabs(grid, input, opt, &measure, nullptr, consumer);
}

}  // namespace stenomap
