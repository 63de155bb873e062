#include "methods/lumen/intensity_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace stenomap {
namespace {

constexpr double kLo = -1024, kHi = 3072, kBin = 5;

struct Histogram {
  std::vector<double> counts;
  int bin(double hu) const { return static_cast<int>(std::floor((hu - kLo) / kBin)); }
  double centre(int b) const { return kLo + (b + 0.5) * kBin; }
};

Histogram histogram(const Volume<float>& ct) {
  Histogram h;
  h.counts.assign(static_cast<size_t>(std::ceil((kHi - kLo) / kBin)), 0.0);
  // Every voxel of small volumes, a regular subsample of large ones (the modes do not move).
  const size_t step = std::max<size_t>(1, ct.voxels() / 4000000);
  for (size_t i = 0; i < ct.voxels(); i += step) {
    const float v = ct[i];
    if (!std::isfinite(v)) continue;
    const int b = std::clamp(h.bin(std::clamp<double>(v, kLo, kHi)), 0, static_cast<int>(h.counts.size()) - 1);
    h.counts[b] += 1;
  }
  // Smoothed by a Gaussian of 3 bins (15 HU) so that noise does not make false modes.
  std::vector<double> s(h.counts.size(), 0.0);
  for (size_t i = 0; i < s.size(); ++i)
    for (int k = -9; k <= 9; ++k) {
      const int64_t j = static_cast<int64_t>(i) + k;
      if (j >= 0 && j < static_cast<int64_t>(s.size())) s[i] += h.counts[j] * std::exp(-0.5 * k * k / 9.0);
    }
  h.counts = std::move(s);
  return h;
}

// The highest local maximum of the histogram in [lo, hi] (a mode, not the slope of a
// neighbouring one); -1 when there is none.
int mode_in(const Histogram& h, double lo, double hi) {
  const int n = static_cast<int>(h.counts.size());
  const int b0 = std::max(1, h.bin(lo)), b1 = std::min(n - 2, h.bin(hi));
  int best = -1;
  for (int b = b0; b <= b1; ++b) {
    const bool peak = h.counts[b] > 0 && h.counts[b - 1] <= h.counts[b] && h.counts[b + 1] < h.counts[b];
    if (peak && (best < 0 || h.counts[b] > h.counts[best])) best = b;
  }
  return best;
}

}  // namespace

IntensityModel estimate_intensity_model(const Volume<float>& ct, const IntensityModelParams& p) {
  IntensityModel m;
  const Histogram h = histogram(ct);
  const int t = mode_in(h, p.tissue_lo_hu, p.tissue_hi_hu);
  m.tissue_hu = t >= 0 ? h.centre(t) : 0.5 * (p.tissue_lo_hu + p.tissue_hi_hu);
  const int l = mode_in(h, p.lumen_lo_hu, 1000);
  if (l < 0) {
    m.note = fmt::format("no contrast-enhanced blood (no histogram mode in [{:g}, 1000] HU): no vessels to follow",
                         p.lumen_lo_hu);
    m.lumen_hu = p.lumen_lo_hu;
  } else {
    m.lumen_hu = h.centre(l);
    m.lumen_found = true;
  }
  m.threshold_hu = m.tissue_hu + p.threshold_fraction * (m.lumen_hu - m.tissue_hu);
  m.calcium_hu = calcium_threshold(m.tissue_hu, m.lumen_hu, p.calcium_factor);
  return m;
}


}  // namespace stenomap
