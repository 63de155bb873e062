#include "methods/texture/adaptive_growing.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "framework/util/error.h"
#include "methods/texture/running_moments.h"
#include "methods/texture/similarity_tests.h"

namespace stenomap::texture {

std::vector<std::array<int, 3>> hull_offsets(int r) {
  std::vector<std::array<int, 3>> out;
  int lo = r > 0 ? (r - 1) * (r - 1) : -1, hi = r * r;
  for (int z = -r; z <= r; ++z)
    for (int y = -r; y <= r; ++y)
      for (int x = -r; x <= r; ++x) {
        int d2 = x * x + y * y + z * z;
        if (d2 > lo && d2 <= hi) out.push_back({x, y, z});
      }
  return out;
}

namespace {

struct Hull {
  std::vector<std::array<int, 3>> offsets;
  std::vector<int64_t> linear;  // offsets in the image's index space
};

class Grower {
 public:
  Grower(const Volume<float>& image, const GrowingOptions& o, const uint8_t* within)
      : image_(image), within_(within), r_max_(o.r_max), jarque_bera_(o.alpha_normality), welch_(o.alpha_similarity) {
    for (int r = 0; r <= r_max_; ++r) {
      Hull h;
      h.offsets = hull_offsets(r);
      for (auto& d : h.offsets) h.linear.push_back(d[0] + image.nx() * (d[1] + image.ny() * int64_t(d[2])));
      hulls_.push_back(std::move(h));
    }
  }

  // Moments of hull r around voxel (x, y, z), clipped to the image.
  RunningMoments hull_moments(int r, int64_t x, int64_t y, int64_t z, size_t index, bool interior) const {
    const float* v = image_.data();
    double shift = v[index], s1 = 0, s2 = 0, s3 = 0, s4 = 0, n = 0;
    auto accumulate = [&](double value) {
      double d = value - shift, d2 = d * d;
      s1 += d;
      s2 += d2;
      s3 += d2 * d;
      s4 += d2 * d2;
    };
    const Hull& h = hulls_[r];
    if (interior && !within_) {
      for (int64_t off : h.linear) accumulate(v[index + off]);
      n = double(h.linear.size());
    } else {
      for (size_t k = 0; k < h.offsets.size(); ++k) {
        const auto& d = h.offsets[k];
        if (!interior && !image_.inside(x + d[0], y + d[1], z + d[2])) continue;
        if (within_ && !within_[index + h.linear[k]]) continue;
        accumulate(v[index + h.linear[k]]);
        n += 1;
      }
    }
    return moments_from_power_sums(n, shift, s1, s2, s3, s4);
  }

  void grow(size_t index, float& mean, float& std, uint8_t& radius) const {
    int64_t nx = image_.nx(), ny = image_.ny();
    int64_t x = int64_t(index) % nx, y = (int64_t(index) / nx) % ny, z = int64_t(index) / (nx * ny);
    bool interior = x >= r_max_ && y >= r_max_ && z >= r_max_ && x + r_max_ < nx && y + r_max_ < ny &&
                    z + r_max_ < image_.nz();
    RunningMoments sphere = merge(hull_moments(0, x, y, z, index, interior), hull_moments(1, x, y, z, index, interior));
    int r = 1;
    for (int next = 2; next <= r_max_; ++next) {
      RunningMoments hull = hull_moments(next, x, y, z, index, interior);
      if (hull.n < 2 || !jarque_bera_.normal(hull) || !welch_.same_mean(hull, sphere)) break;
      sphere = merge(sphere, hull);
      r = next;
    }
    mean = float(sphere.mean);
    std = float(std::sqrt(sphere.variance()));
    radius = uint8_t(r);
  }

 private:
  const Volume<float>& image_;
  const uint8_t* within_;
  int r_max_;
  JarqueBeraTest jarque_bera_;
  WelchTest welch_;
  std::vector<Hull> hulls_;
};

}  // namespace

LocalStatistics adaptive_growing(const Volume<float>& image, const std::vector<size_t>& voxels,
                                 const GrowingOptions& options, const Volume<uint8_t>* within) {
  if (within && !within->geometry().same_grid(image.geometry()))
    throw usage_error("adaptive growing", "the neighbourhood mask is on another grid than the image");
  if (options.r_max < 1 || options.r_max > 32)
    throw usage_error("adaptive growing", "r_max must be in 1..32 voxels, got " + std::to_string(options.r_max));
  for (double a : {options.alpha_normality, options.alpha_similarity})
    if (!(a > 0 && a < 1)) throw usage_error("adaptive growing", "significance levels must be in (0, 1)");
  Grower grower(image, options, within ? within->data() : nullptr);
  LocalStatistics out;
  out.mean.resize(voxels.size());
  out.std.resize(voxels.size());
  out.radius.resize(voxels.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, voxels.size(), 256), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t i = range.begin(); i < range.end(); ++i) grower.grow(voxels[i], out.mean[i], out.std[i], out.radius[i]);
  });
  return out;
}

}  // namespace stenomap::texture
