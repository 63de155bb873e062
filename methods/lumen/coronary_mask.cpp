#include "methods/lumen/coronary_mask.h"

#include <algorithm>

#include "framework/volume/distance_transform.h"
#include "framework/render/gl_gaussian_blur.h"
#include "framework/volume/gaussian_blur.h"

namespace stenomap {

std::vector<std::vector<size_t>> connected_components(const Volume<uint8_t>& mask) {
  Volume<uint8_t> seen(mask.geometry());
  std::vector<std::vector<size_t>> comps;
  std::vector<size_t> stack;
  const int64_t nx = mask.nx(), ny = mask.ny(), nz = mask.nz();
  for (size_t start = 0; start < mask.voxels(); ++start) {
    if (!mask[start] || seen[start]) continue;
    std::vector<size_t> comp;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      comp.push_back(i);
      const int64_t x = i % nx, y = (i / nx) % ny, z = i / (nx * ny);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int64_t X = x + dx, Y = y + dy, Z = z + dz;
            if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
            const size_t j = mask.index(X, Y, Z);
            if (mask[j] && !seen[j]) {
              seen[j] = 1;
              stack.push_back(j);
            }
          }
    }
    std::sort(comp.begin(), comp.end());
    comps.push_back(std::move(comp));
  }
  std::stable_sort(comps.begin(), comps.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return comps;
}

CoronaryMask coronary_mask(const Volume<float>& ct, const IntensityModel& model, const CoronaryMaskParams& p) {
  CoronaryMask m;
  m.lumen = ct.like<uint8_t>();
  {
    Volume<float> smooth = ct.clone();
    if (p.backend == ComputeBackend::Gl) render::gl_gaussian_blur(smooth, p.smooth_mm);
    else gaussian_blur(smooth, p.smooth_mm);
    for (size_t i = 0; i < ct.voxels(); ++i) m.lumen[i] = smooth[i] >= model.threshold_hu;
  }

  const double max_radius = 0.5 * p.max_diameter_mm;
  const Volume<float> depth = distance_to_background_mm(m.lumen);
  Volume<uint8_t> core = m.lumen.like<uint8_t>();
  bool any_core = false;
  for (size_t i = 0; i < core.voxels(); ++i) any_core |= (core[i] = depth[i] > max_radius) != 0;
  if (any_core) {
    m.to_wide_mm = distance_to_mask_mm(core);
    for (size_t i = 0; i < core.voxels(); ++i) {
      float& d = m.to_wide_mm[i];
      if (d <= max_radius + kWideMarginMm) m.lumen[i] = 0;  // part of a wide structure
      d -= static_cast<float>(max_radius + kWideMarginMm);
    }
  }
  const auto& s = ct.geometry().spacing;
  const double voxel_mm3 = s[0] * s[1] * s[2];
  for (const auto& comp : connected_components(m.lumen))
    if (comp.size() * voxel_mm3 < p.min_component_mm3)
      for (size_t i : comp) m.lumen[i] = 0;
  return m;
}

}  // namespace stenomap
