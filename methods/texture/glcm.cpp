#include "methods/texture/glcm.h"

#include <algorithm>
#include <cmath>

#include "framework/util/error.h"

namespace stenomap::texture {

const std::array<std::array<int, 3>, kGlcmDirections>& glcm_directions() {
  static const std::array<std::array<int, 3>, kGlcmDirections> d{{{1, 0, 0},
                                                                   {0, 1, 0},
                                                                   {0, 0, 1},
                                                                   {1, 1, 0},
                                                                   {1, -1, 0},
                                                                   {1, 0, 1},
                                                                   {1, 0, -1},
                                                                   {0, 1, 1},
                                                                   {0, 1, -1},
                                                                   {1, 1, 1},
                                                                   {1, 1, -1},
                                                                   {1, -1, 1},
                                                                   {1, -1, -1}}};
  return d;
}

Aggregation aggregation_from_string(const std::string& s) {
  if (s == "averaged") return Aggregation::Averaged;
  if (s == "merged") return Aggregation::Merged;
  throw usage_error("aggregation", "expected averaged or merged, got '" + s + "'");
}

const char* to_string(Aggregation a) { return a == Aggregation::Averaged ? "averaged" : "merged"; }

void GlcmCounts::reset(int ng, Aggregation a) {
  levels = ng;
  matrices = a == Aggregation::Merged ? 1 : kGlcmDirections;
  counts.assign(size_t(matrices) * ng * ng, 0);
}

namespace {

// Calls pair(u, v) for every u in the box with v = u + d also in the box, row by row:
// row(first_index, count, offset).
template <class Row>
void for_each_box_row(const Volume<uint8_t>& levels, const Box& box, const std::array<int, 3>& d, Row&& row) {
  std::array<int64_t, 3> lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = box.lo[k] + std::max(0, -d[k]);
    hi[k] = box.hi[k] - std::max(0, d[k]);
    if (lo[k] > hi[k]) return;
  }
  int64_t offset = d[0] + levels.nx() * (d[1] + levels.ny() * int64_t(d[2]));
  for (int64_t z = lo[2]; z <= hi[2]; ++z)
    for (int64_t y = lo[1]; y <= hi[1]; ++y) row(levels.index(lo[0], y, z), hi[0] - lo[0] + 1, offset);
}

}  // namespace

void count_box_pairs(const Volume<uint8_t>& levels, const Box& box, GlcmCounts& c, const Volume<uint8_t>* within) {
  const uint8_t* l = levels.data();
  const uint8_t* in = within ? within->data() : nullptr;
  int ng = c.levels;
  for (int d = 0; d < kGlcmDirections; ++d) {
    uint32_t* m = c.matrix(d);
    for_each_box_row(levels, box, glcm_directions()[d], [&](size_t first, int64_t count, int64_t offset) {
      const uint8_t* a = l + first;
      const uint8_t* b = a + offset;
      if (!in) {
        for (int64_t i = 0; i < count; ++i) ++m[a[i] * ng + b[i]];
        return;
      }
      const uint8_t* ia = in + first;
      const uint8_t* ib = ia + offset;
      for (int64_t i = 0; i < count; ++i)
        if (ia[i] && ib[i]) ++m[a[i] * ng + b[i]];
    });
  }
}

// Every direction has d_x in {0, 1}: a pair touches the plane through its first voxel
// when d_x = 0 or the plane is the first one, through its second voxel otherwise.
void count_plane_pairs(const Volume<uint8_t>& levels, const Box& box, int64_t plane_x, int sign, GlcmCounts& c,
                       const Volume<uint8_t>* within) {
  const uint8_t* l = levels.data();
  const uint8_t* in = within ? within->data() : nullptr;
  const int ng = c.levels;
  const uint32_t step = uint32_t(sign);  // -1 wraps: unsigned arithmetic is modular
  for (int d = 0; d < kGlcmDirections; ++d) {
    const auto& dir = glcm_directions()[d];
    int64_t first_x = dir[0] == 0 || plane_x == box.lo[0] ? plane_x : plane_x - 1;
    if (first_x + dir[0] > box.hi[0] || first_x < box.lo[0]) continue;
    Box row = box;
    row.lo[0] = first_x;
    row.hi[0] = first_x + dir[0];
    uint32_t* m = c.matrix(d);
    for_each_box_row(levels, row, dir, [&](size_t u, int64_t, int64_t offset) {
      if (!in || (in[u] && in[u + offset])) m[l[u] * ng + l[u + offset]] += step;
    });
  }
}

const std::array<const char*, 6>& texture_feature_names() {
  static const std::array<const char*, 6> n{"energy", "contrast", "correlation", "homogeneity", "entropy", "idm"};
  return n;
}

std::array<double, 6> as_array(const TextureFeatures& f) {
  return {f.energy, f.contrast, f.correlation, f.homogeneity, f.entropy, f.idm};
}

namespace {

// Table 4.1 on one symmetric matrix S = c + c^T; false when it has no pairs.
bool matrix_features(const uint32_t* c, int ng, TextureFeatures& f) {
  double n = 0, mu = 0;
  for (int i = 0; i < ng; ++i)
    for (int j = 0; j < ng; ++j) {
      double s = double(c[i * ng + j]) + c[j * ng + i];
      n += s;
      mu += i * s;
    }
  if (n == 0) return false;
  mu /= n;
  double sum_sq = 0, contrast = 0, homogeneity = 0, idm = 0, s_log_s = 0, var = 0, cov = 0;
  for (int i = 0; i < ng; ++i)
    for (int j = 0; j < ng; ++j) {
      double s = double(c[i * ng + j]) + c[j * ng + i];
      if (s == 0) continue;
      double diff = i - j;
      sum_sq += s * s;
      contrast += diff * diff * s;
      homogeneity += s / (1 + std::abs(diff));
      idm += s / (1 + diff * diff);
      s_log_s += s * std::log2(s);
      var += (i - mu) * (i - mu) * s;
      cov += (i - mu) * (j - mu) * s;
    }
  f.energy = sum_sq / (n * n);
  f.contrast = contrast / n;
  f.homogeneity = homogeneity / n;
  f.idm = idm / n;
  f.entropy = std::log2(n) - s_log_s / n;
  f.correlation = var > 0 ? cov / var : 1.0;
  return true;
}

}  // namespace

TextureFeatures glcm_features(const GlcmCounts& c, Aggregation a) {
  TextureFeatures out;
  if (c.matrices == 1) {
    matrix_features(c.matrix(0), c.levels, out);
    return out;
  }
  if (a == Aggregation::Merged) {
    std::vector<uint32_t> sum(size_t(c.levels) * c.levels, 0);
    for (int d = 0; d < kGlcmDirections; ++d)
      for (size_t k = 0; k < sum.size(); ++k) sum[k] += c.matrix(d)[k];
    matrix_features(sum.data(), c.levels, out);
    return out;
  }
  std::array<double, 6> total{};
  int used = 0;
  for (int d = 0; d < kGlcmDirections; ++d) {
    TextureFeatures f;
    if (!matrix_features(c.matrix(d), c.levels, f)) continue;
    auto v = as_array(f);
    for (size_t k = 0; k < v.size(); ++k) total[k] += v[k];
    ++used;
  }
  if (used == 0) return out;
  for (double& t : total) t /= used;
  return {total[0], total[1], total[2], total[3], total[4], total[5]};
}

}  // namespace stenomap::texture
