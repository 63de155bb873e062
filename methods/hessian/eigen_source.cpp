#include "methods/hessian/eigen_source.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace stenomap {

HessianOptions hessian_options(double sigma_mm, int window, bool scale_normalized, double intensity_scale) {
  HessianOptions o;
  o.sigma_mm = sigma_mm;
  o.window = window;
  o.scale_normalized = scale_normalized;
  o.intensity_scale = intensity_scale;
  return o;
}

int scaled_window(int window, double k) { return 2 * static_cast<int>(std::lround((window - 1) / 2.0 * k)) + 1; }

std::shared_ptr<const EigenFields> eigen_fields(const Volume<float>& image, const HessianOptions& opt,
                                                const std::string& input_tag, const SliceProvider& input,
                                                EigenFieldCache* cache) {
  if (cache) return cache->get(image, opt, input_tag, input);
  return std::make_shared<const EigenFields>(compute_eigen_fields(image, opt, input));
}

void for_each_eigen_part(const Volume<float>& image, const HessianOptions& opt, const std::string& input_tag,
                         const SliceProvider& input, EigenFieldCache* cache,
                         const std::function<void(const EigenSlab&)>& consumer) {
  if (!cache) {
    for_each_eigen_slab(image.geometry(), input, opt, consumer);
    return;
  }
  HessianOptions key = opt;
  key.active = nullptr;  // cached fields are whole: every voxel, whatever the caller needs
  const auto f = cache->get(image, key, input_tag, input);
  const int64_t nz = image.nz(), slice = image.nx() * image.ny();
  const int64_t step = std::max<int64_t>(1, (1 << 15) / std::max<int64_t>(1, slice));
  tbb::parallel_for(int64_t{0}, (nz + step - 1) / step, [&](int64_t part) {
    EigenSlab s;
    s.z0 = part * step;
    s.z1 = std::min(nz, s.z0 + step);
    const size_t off = static_cast<size_t>(s.z0 * slice);
    s.l1 = f->l1.data() + off;
    s.l2 = f->l2.data() + off;
    s.l3 = f->l3.data() + off;
    s.g = f->g.empty() ? nullptr : f->g.data() + off;
    consumer(s);
  });
}

}  // namespace stenomap
