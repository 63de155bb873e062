#include "methods/lumen/lumen_centring.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "framework/volume/interpolate.h"

namespace stenomap {
namespace {

using Vec = std::array<double, 3>;

// The offsets' smoothing along the arc (Gaussian sigma) and its truncation: a section's
// centroid moves with the noise, a lumen's axis does not.
constexpr double kCentroidSmoothMm = 1.0;
constexpr double kWindowSigmas = 3.0;

// A point of a section's lumen: at least its half level between blood and background,
// and below its calcium level.
bool in_lumen(const Volume<float>& ct, const CrossSection& cs, const Vec& x) {
  const double v = sample_linear(ct, x);
  return v >= 0.5 * (cs.lumen_hu + cs.background_hu) && v < cs.calcium_hu;
}

}  // namespace

Branch lumen_centred_branch(const Volume<float>& ct, const Branch& branch, const std::vector<CrossSection>& sections,
                            double tangent_mm) {
  Branch out = branch;
  const size_t n = std::min(branch.points.size(), sections.size());
  if (n == 0) return out;
  const std::vector<double> r_local = local_radii(branch);
  std::vector<Vec> offset(n, {0, 0, 0});
  std::vector<uint8_t> valid(n, 0);
  for (size_t k = 0; k < n; ++k) {
    if (!sections[k].has_centroid) continue;
    const Vec& c = sections[k].centroid_mm;
    const Vec& x = branch.points[k].position_mm;
    offset[k] = {c[0] - x[0], c[1] - x[1], c[2] - x[2]};
    valid[k] = std::hypot(offset[k][0], offset[k][1], offset[k][2]) <= r_local[k] && in_lumen(ct, sections[k], c);
  }
  const double reach = kWindowSigmas * kCentroidSmoothMm;
  size_t lo = 0, hi = 0;  // the points within reach of arc (the arc increases along the branch)
  for (size_t k = 0; k < n; ++k) {
    const double s = branch.points[k].arc_mm;
    while (lo < n && branch.points[lo].arc_mm < s - reach) ++lo;
    while (hi < n && branch.points[hi].arc_mm <= s + reach) ++hi;
    Vec acc{0, 0, 0};
    double wsum = 0;
    for (size_t j = lo; j < hi; ++j) {
      if (!valid[j]) continue;
      const double d = (branch.points[j].arc_mm - s) / kCentroidSmoothMm;
      const double w = std::exp(-0.5 * d * d);
      for (int a = 0; a < 3; ++a) acc[a] += w * offset[j][a];
      wsum += w;
    }
    if (wsum <= 0) continue;
    Vec x = branch.points[k].position_mm;
    for (int a = 0; a < 3; ++a) x[a] += acc[a] / wsum;
    if (in_lumen(ct, sections[k], x)) out.points[k].position_mm = x;
  }
  chord_tangents(out.points, tangent_mm);
  return out;
}

}  // namespace stenomap
