#include "methods/hessian/hessian_eigen.h"

#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <vector>

#include "framework/util/error.h"
#include "methods/hessian/gaussian_kernels.h"
#include "methods/hessian/gl_hessian_eigen.h"
#include "methods/hessian/symmetric_eigen3.h"

namespace stenomap {

namespace {

inline int64_t clamp_index(int64_t i, int64_t n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }

// Fused, symmetric correlation of one source with NK kernels (output o is of odd order
// iff bit o of OddMask; even orders are symmetric, odd ones antisymmetric):
//   out_o[j] = k_o[0] row(i)[j] + sum_{t>0} k_o[t] (row(i+t)[j] +- row(i-t)[j]),
// over `count` contiguous floats. Register-blocked: a block of kBlock outputs of every
// kernel is accumulated over all taps before it is stored, so each source float is
// loaded once per tap for all kernels and no partial sum goes through memory (the
// tap-outer form was bound by those loads and stores). row() maps an index, possibly
// outside the volume, to data.
constexpr size_t kBlock = 16;

template <int NK, unsigned OddMask, class RowFn>
void correlate_fused(const GaussianKernel* const* k, int64_t i, size_t count, RowFn row, float* const* out) {
  const int r = k[0]->radius;
  // Called per row: the row pointers and taps live on the stack unless the window is
  // wider than 129 voxels.
  constexpr int kStackRadius = 64;
  const float* stack_rows[2 * kStackRadius + 1];
  float stack_weights[NK * (kStackRadius + 1)];
  std::vector<const float*> heap_rows;
  std::vector<float> heap_weights;
  const float** rows = stack_rows;
  float* weights = stack_weights;
  if (r > kStackRadius) {
    heap_rows.resize(static_cast<size_t>(2 * r + 1)), heap_weights.resize(static_cast<size_t>(NK * (r + 1)));
    rows = heap_rows.data(), weights = heap_weights.data();
  }
  for (int t = -r; t <= r; ++t) rows[t + r] = row(i + t);
  const float* const* plus = rows + r;  // plus[t] = row(i + t), plus[-t] = row(i - t)
  for (int o = 0; o < NK; ++o)
    for (int t = 0; t <= r; ++t) weights[o * (r + 1) + t] = (*k[o])[t];
  const float* w = weights;
  auto tap = [](int o, float sum, float diff) { return ((OddMask >> o) & 1u) ? diff : sum; };
  size_t j = 0;
  for (; j + kBlock <= count; j += kBlock) {
    float acc[NK][kBlock];
    const float* c = plus[0] + j;
    for (int o = 0; o < NK; ++o)
      for (size_t q = 0; q < kBlock; ++q) acc[o][q] = w[o * (r + 1)] * c[q];
    for (int t = 1; t <= r; ++t) {
      const float* __restrict a = plus[t] + j;
      const float* __restrict b = plus[-t] + j;
      for (size_t q = 0; q < kBlock; ++q) {
        const float sum = a[q] + b[q], diff = a[q] - b[q];
        for (int o = 0; o < NK; ++o) acc[o][q] += w[o * (r + 1) + t] * tap(o, sum, diff);
      }
    }
    for (int o = 0; o < NK; ++o)
      for (size_t q = 0; q < kBlock; ++q) out[o][j + q] = acc[o][q];
  }
  for (; j < count; ++j) {
    float acc[NK];
    for (int o = 0; o < NK; ++o) acc[o] = w[o * (r + 1)] * plus[0][j];
    for (int t = 1; t <= r; ++t) {
      const float sum = plus[t][j] + plus[-t][j], diff = plus[t][j] - plus[-t][j];
      for (int o = 0; o < NK; ++o) acc[o] += w[o * (r + 1) + t] * tap(o, sum, diff);
    }
    for (int o = 0; o < NK; ++o) out[o][j] = acc[o];
  }
}

// Eigenvalues of one row of Hessian components (xx, yy, zz, xy, xz, yz), written as
// float. Plain pointers so the loop vectorises (with libmvec's acos/cos).
void eigenvalues_of_row(const std::vector<float> (&h)[6], int64_t n, float* __restrict o1, float* __restrict o2,
                        float* __restrict o3) {
  const float* __restrict xx = h[0].data();
  const float* __restrict yy = h[1].data();
  const float* __restrict zz = h[2].data();
  const float* __restrict xy = h[3].data();
  const float* __restrict xz = h[4].data();
  const float* __restrict yz = h[5].data();
  for (int64_t x = 0; x < n; ++x) {
    auto l = symmetric_eigenvalues(xx[x], yy[x], zz[x], xy[x], xz[x], yz[x]);
    o1[x] = static_cast<float>(l[0]);
    o2[x] = static_cast<float>(l[1]);
    o3[x] = static_cast<float>(l[2]);
  }
}

struct Kernels {
  GaussianKernel g[3][3];  // [axis][order]
  // The x kernels of the six components (xx, yy, zz, xy, xz, yz), each times its
  // physical scale (index derivatives / spacings, sigma^2, intensity).
  GaussianKernel x[6];
};

// Component c of the Hessian: its x derivative order and its y-filtered source a[].
constexpr int kOrderX[6] = {2, 0, 0, 1, 1, 0}, kSourceA[6] = {0, 2, 5, 1, 3, 4};

struct SlabScratch {
  std::vector<float> input;             // input slices with halo
  std::vector<float> s0, s1, s2;        // z-filtered slice (orders 0, 1, 2 along z)
  std::vector<float> a[6];              // y-filtered: 00, 10, 20, 01, 11, 02 (y order, z order)
  std::vector<float> pad[6];            // one x row padded by the radius
  std::vector<float> h[6];              // one row of Hessian components
  std::vector<float> l1, l2, l3, g;
};

void ensure(std::vector<float>& v, size_t n) {
  if (v.size() < n) v.resize(n);
}

// z pass of rows [y0, y1) of slice z: the input buffer holds the halo slices
// (border-replicated); s0, s1, s2 = orders 0, 1, 2 along z, at the rows' offsets.
template <class SliceFn>
void z_pass(const Kernels& K, SliceFn in_slice, int64_t z, int64_t y0, int64_t y1, int64_t nx, SlabScratch& S) {
  const size_t off = static_cast<size_t>(y0 * nx), count = static_cast<size_t>((y1 - y0) * nx);
  const GaussianKernel* kz[3] = {&K.g[2][0], &K.g[2][1], &K.g[2][2]};
  float* outs[3] = {S.s0.data() + off, S.s1.data() + off, S.s2.data() + off};
  correlate_fused<3, 0b010>(kz, z, count, [&](int64_t zz) { return in_slice(zz) + off; }, outs);
}

// y pass of columns [c0, c1) of row y of the z-filtered slice: a[] = (y order, z order)
// 00, 10, 20 from s0; 01, 11 from s1; 02 from s2.
void y_pass(const Kernels& K, int64_t y, int64_t nx, int64_t ny, int64_t c0, int64_t c1, SlabScratch& S) {
  const size_t off = static_cast<size_t>(y * nx + c0), count = static_cast<size_t>(c1 - c0);
  auto rows_of = [&](const float* src) {
    return [src, nx, ny, c0](int64_t yy) { return src + static_cast<size_t>(clamp_index(yy, ny) * nx + c0); };
  };
  const GaussianKernel* ky[3] = {&K.g[1][0], &K.g[1][1], &K.g[1][2]};
  float* from_s0[3] = {S.a[0].data() + off, S.a[1].data() + off, S.a[2].data() + off};
  float* from_s1[2] = {S.a[3].data() + off, S.a[4].data() + off};
  float* from_s2[1] = {S.a[5].data() + off};
  correlate_fused<3, 0b010>(ky, y, count, rows_of(S.s0.data()), from_s0);
  correlate_fused<2, 0b10>(ky, y, count, rows_of(S.s1.data()), from_s1);
  correlate_fused<1, 0b0>(ky, y, count, rows_of(S.s2.data()), from_s2);
}

// x pass of row y and its eigenvalues: each component's row, border-replicated by the
// radius, correlated with its scaled x kernel, then l1 >= l2 >= l3 per voxel.
// Only columns [lo, hi) are computed (the others are 0): they read a[] in
// [lo - r, hi + r), which the y pass filled, or the replicated border.
void x_pass_and_eigenvalues(const Kernels& K, int64_t y, int64_t nx, int r, int64_t lo, int64_t hi, SlabScratch& S,
                            float* out1, float* out2, float* out3) {
  for (int c = 0; c < 6; ++c) {
    const float* row = S.a[kSourceA[c]].data() + static_cast<size_t>(y * nx);
    float* p = S.pad[c].data();
    for (int i = 0; i < r; ++i) p[i] = row[0], p[r + nx + i] = row[nx - 1];
    std::copy(row, row + nx, p + r);
    const GaussianKernel* kx[1] = {&K.x[c]};
    float* out[1] = {S.h[c].data()};
    const float* q = p + r + lo;
    auto at = [q](int64_t t) { return q + t; };
    if (kOrderX[c] == 1)
      correlate_fused<1, 0b1>(kx, 0, static_cast<size_t>(hi - lo), at, out);
    else
      correlate_fused<1, 0b0>(kx, 0, static_cast<size_t>(hi - lo), at, out);
  }
  const size_t base = static_cast<size_t>(y * nx);
  eigenvalues_of_row(S.h, hi - lo, out1 + base + lo, out2 + base + lo, out3 + base + lo);
  for (float* o : {out1, out2, out3}) {
    std::fill(o + base, o + base + lo, 0.f);
    std::fill(o + base + hi, o + base + nx, 0.f);
  }
}

// G_l1 = |grad l1| of slices [z0, z1) by central differences per voxel (one-sided at
// the border), from l1 over the eigen range [e0, e1).
void lambda1_gradient(const float* L, int64_t e0, int64_t e1, int64_t z0, int64_t z1, int64_t nx, int64_t ny,
                      float* out) {
  const size_t slice = static_cast<size_t>(nx * ny);
  for (int64_t z = z0; z < z1; ++z) {
    const int64_t zm = std::max(e0, z - 1), zp = std::min(e1 - 1, z + 1);
    const float fz = 1.f / static_cast<float>(zp - zm);
    const float* lz = L + static_cast<size_t>(z - e0) * slice;
    const float* lzm = L + static_cast<size_t>(zm - e0) * slice;
    const float* lzp = L + static_cast<size_t>(zp - e0) * slice;
    float* g = out + static_cast<size_t>(z - z0) * slice;
    for (int64_t y = 0; y < ny; ++y) {
      const int64_t ym = std::max<int64_t>(0, y - 1), yp = std::min(ny - 1, y + 1);
      const float fy = 1.f / static_cast<float>(std::max<int64_t>(1, yp - ym));
      for (int64_t x = 0; x < nx; ++x) {
        const int64_t xm = std::max<int64_t>(0, x - 1), xp = std::min(nx - 1, x + 1);
        const float fx = 1.f / static_cast<float>(std::max<int64_t>(1, xp - xm));
        const size_t i = static_cast<size_t>(y * nx + x);
        float dx = (lz[y * nx + xp] - lz[y * nx + xm]) * fx;
        float dy = (lz[yp * nx + x] - lz[ym * nx + x]) * fy;
        float dz = zp > zm ? (lzp[i] - lzm[i]) * fz : 0.f;
        g[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
      }
    }
  }
}

}  // namespace

SliceProvider slices_of(const Volume<float>& image) {
  return [&image](int64_t z, float* out) {
    const size_t slice = static_cast<size_t>(image.nx() * image.ny());
    std::copy(image.data() + slice * z, image.data() + slice * (z + 1), out);
  };
}

void for_each_eigen_slab(const Geometry& grid, const SliceProvider& input, const HessianOptions& opt,
                         const std::function<void(const EigenSlab&)>& consumer) {
  if (opt.backend == ComputeBackend::Gl) return gl_for_each_eigen_slab(grid, input, opt, consumer);
  if (opt.window < 3 || opt.window % 2 == 0)
    throw usage_error("window", "must be an odd number of voxels >= 3, got " + std::to_string(opt.window));
  if (!(opt.sigma_mm > 0)) throw usage_error("sigma", "must be > 0 mm");
  const int64_t nx = grid.size[0], ny = grid.size[1], nz = grid.size[2];
  const size_t slice = static_cast<size_t>(nx * ny);
  if (slice == 0 || nz == 0) return;

  Kernels K;
  for (int axis = 0; axis < 3; ++axis)
    for (int order = 0; order < 3; ++order)
      K.g[axis][order] = gaussian_kernel(opt.sigma_mm / grid.spacing[axis], opt.window, order);
  const int r = opt.window / 2;

  // Physical scale of each component (index derivatives / spacings), sigma^2 and intensity.
  const double norm = (opt.scale_normalized ? opt.sigma_mm * opt.sigma_mm : 1.0) * opt.intensity_scale;
  const double sx = grid.spacing[0], sy = grid.spacing[1], sz = grid.spacing[2];
  const float cxx = static_cast<float>(norm / (sx * sx)), cyy = static_cast<float>(norm / (sy * sy)),
              czz = static_cast<float>(norm / (sz * sz)), cxy = static_cast<float>(norm / (sx * sy)),
              cxz = static_cast<float>(norm / (sx * sz)), cyz = static_cast<float>(norm / (sy * sz));

  const float scale[6] = {cxx, cyy, czz, cxy, cxz, cyz};
  for (int c = 0; c < 6; ++c) {
    K.x[c] = K.g[0][kOrderX[c]];
    for (float& w : K.x[c].taps) w *= scale[c];
  }

  if (opt.active && opt.gradient) throw usage_error("gradient", "an active mask cannot be combined with the eigenvalue gradient");
  // The active extent [lo, hi) of each row (z, y): from its first to past its last
  // active voxel (hi = 0 without one); a slice is active if any of its rows is.
  std::vector<int32_t> row_lo, row_hi;
  std::vector<uint8_t> slice_active;
  if (opt.active) {
    row_lo.assign(static_cast<size_t>(ny * nz), 0), row_hi.assign(static_cast<size_t>(ny * nz), 0);
    slice_active.assign(static_cast<size_t>(nz), 0);
    tbb::parallel_for(int64_t(0), nz, [&](int64_t z) {
      for (int64_t y = 0; y < ny; ++y) {
        const uint8_t* a = opt.active + static_cast<size_t>((z * ny + y) * nx);
        int64_t lo = 0, hi = nx;
        while (lo < nx && !a[lo]) ++lo;
        while (hi > lo && !a[hi - 1]) --hi;
        if (lo == nx) lo = hi = 0;
        row_lo[static_cast<size_t>(z * ny + y)] = static_cast<int32_t>(lo);
        row_hi[static_cast<size_t>(z * ny + y)] = static_cast<int32_t>(hi);
        slice_active[static_cast<size_t>(z)] |= hi > lo;
      }
    });
  }
  auto extent = [&](int64_t z, int64_t y) -> std::pair<int64_t, int64_t> {
    if (!opt.active) return {0, nx};
    const size_t i = static_cast<size_t>(z * ny + y);
    return {row_lo[i], row_hi[i]};
  };
  auto is_active_row = [&](int64_t z, int64_t y) { return !opt.active || row_hi[static_cast<size_t>(z * ny + y)] > 0; };
  auto is_active_slice = [&](int64_t z) { return !opt.active || slice_active[static_cast<size_t>(z)]; };

  int64_t slab = opt.slab > 0 ? opt.slab : std::clamp<int64_t>(int64_t(4'000'000) / std::max<int64_t>(1, nx * ny), 4, 32);
  slab = std::min(slab, nz);
  const int64_t slabs = (nz + slab - 1) / slab;
  tbb::enumerable_thread_specific<SlabScratch> scratch;
  // Rows per tile: its z output (3 rows each, with the halo) and y output (6 each) in
  // about 2 MB (~100 rows of 512). Measured on the 2-core build machine, 512x512x300:
  // 0.5, 1, 2, 4 and 16 MB gave 1.47, 1.42, 1.30, 1.43, 1.40 s; whole slices 1.79 s.
  const int64_t tile = std::max<int64_t>(8, int64_t(2048 * 1024 / 4) / (9 * std::max<int64_t>(1, nx)) - 2 * r);

  tbb::parallel_for(int64_t(0), slabs, [&](int64_t s) {
    SlabScratch& S = scratch.local();
    const int64_t z0 = s * slab, z1 = std::min(nz, z0 + slab);
    const int64_t e0 = opt.gradient ? std::max<int64_t>(0, z0 - 1) : z0;  // eigen range
    const int64_t e1 = opt.gradient ? std::min(nz, z1 + 1) : z1;
    const int64_t in0 = e0 - r, in1 = e1 + r;  // input range (clamped on read)
    const size_t in_count = static_cast<size_t>(in1 - in0), e_count = static_cast<size_t>(e1 - e0);

    ensure(S.l1, e_count * slice), ensure(S.l2, e_count * slice), ensure(S.l3, e_count * slice);
    bool any_active = false;
    for (int64_t z = e0; z < e1; ++z) any_active |= is_active_slice(z);
    if (!any_active) {
      const size_t n = static_cast<size_t>(z1 - z0) * slice;
      std::fill(S.l1.data(), S.l1.data() + n, 0.f), std::fill(S.l2.data(), S.l2.data() + n, 0.f);
      std::fill(S.l3.data(), S.l3.data() + n, 0.f);
      consumer(EigenSlab{z0, z1, S.l1.data(), S.l2.data(), S.l3.data(), nullptr});
      return;
    }
    ensure(S.input, in_count * slice);
    // Load each needed input slice once; clamped indices replicate the border slices.
    for (int64_t z = in0; z < in1; ++z) {
      int64_t c = clamp_index(z, nz);
      float* dst = S.input.data() + static_cast<size_t>(z - in0) * slice;
      if (c != z && z > in0 && clamp_index(z - 1, nz) == c)
        std::copy(dst - slice, dst, dst);
      else
        input(c, dst);
    }
    ensure(S.s0, slice), ensure(S.s1, slice), ensure(S.s2, slice);
    for (auto& v : S.a) ensure(v, slice);
    for (auto& v : S.pad) ensure(v, static_cast<size_t>(nx + 2 * r));
    for (auto& v : S.h) ensure(v, static_cast<size_t>(nx));

    auto in_slice = [&](int64_t z) { return S.input.data() + static_cast<size_t>(z - in0) * slice; };
    for (int64_t z = e0; z < e1; ++z) {
      float* out1 = S.l1.data() + static_cast<size_t>(z - e0) * slice;
      float* out2 = S.l2.data() + static_cast<size_t>(z - e0) * slice;
      float* out3 = S.l3.data() + static_cast<size_t>(z - e0) * slice;
      if (!is_active_slice(z)) {
        std::fill(out1, out1 + slice, 0.f), std::fill(out2, out2 + slice, 0.f), std::fill(out3, out3 + slice, 0.f);
        continue;
      }
      // In tiles of rows, so that a tile's z- and y-filtered rows stay in the core's
      // cache from one pass to the next; a tile's z pass covers its rows and their
      // y halo (clamped at the border), and a tile without an active row is skipped.
      for (int64_t y0 = 0; y0 < ny; y0 += tile) {
        const int64_t y1 = std::min(ny, y0 + tile);
        bool tile_active = false;
        for (int64_t y = y0; y < y1; ++y) tile_active |= is_active_row(z, y);
        if (tile_active) z_pass(K, in_slice, z, std::max<int64_t>(0, y0 - r), std::min(ny, y1 + r), nx, S);
        for (int64_t y = y0; y < y1; ++y) {
          if (is_active_row(z, y)) {
            const auto [lo, hi] = extent(z, y);
            y_pass(K, y, nx, ny, std::max<int64_t>(0, lo - r), std::min(nx, hi + r), S);
            x_pass_and_eigenvalues(K, y, nx, r, lo, hi, S, out1, out2, out3);
            continue;
          }
          const size_t base = static_cast<size_t>(y * nx);
          std::fill(out1 + base, out1 + base + nx, 0.f), std::fill(out2 + base, out2 + base + nx, 0.f);
          std::fill(out3 + base, out3 + base + nx, 0.f);
        }
      }
    }

    EigenSlab view{z0, z1, S.l1.data() + static_cast<size_t>(z0 - e0) * slice,
                   S.l2.data() + static_cast<size_t>(z0 - e0) * slice, S.l3.data() + static_cast<size_t>(z0 - e0) * slice,
                   nullptr};
    if (opt.gradient) {
      ensure(S.g, static_cast<size_t>(z1 - z0) * slice);
      lambda1_gradient(S.l1.data(), e0, e1, z0, z1, nx, ny, S.g.data());
      view.g = S.g.data();
    }
    consumer(view);
  });
}

EigenFields compute_eigen_fields(const Volume<float>& image, const HessianOptions& opt, const SliceProvider& input) {
  EigenFields f{image.like<float>(), image.like<float>(), image.like<float>(), {}};
  if (opt.gradient) f.g = image.like<float>();
  const size_t slice = static_cast<size_t>(image.nx() * image.ny());
  for_each_eigen_slab(image.geometry(), input ? input : slices_of(image), opt, [&](const EigenSlab& s) {
    const size_t off = static_cast<size_t>(s.z0) * slice, n = static_cast<size_t>(s.z1 - s.z0) * slice;
    std::copy(s.l1, s.l1 + n, f.l1.data() + off);
    std::copy(s.l2, s.l2 + n, f.l2.data() + off);
    std::copy(s.l3, s.l3 + n, f.l3.data() + off);
    if (s.g) std::copy(s.g, s.g + n, f.g.data() + off);
  });
  return f;
}

}  // namespace stenomap
