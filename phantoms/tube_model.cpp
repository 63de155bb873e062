#include "phantoms/tube_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "phantoms/centreline.h"

namespace stenomap::phantoms {

namespace {

// Stenosis profile p(u) in [0, 1] over u = (s - s_centre) / length in [-1/2, 1/2]; the
// lumen radius is r(s) = R(s) (1 - o p(u)) for obstruction o (diameter stenosis).
double profile_value(StenosisProfile shape, double u) {
  if (std::abs(u) > 0.5) return 0;
  switch (shape) {
    case StenosisProfile::Cosine:
      return 0.5 * (1 + std::cos(2 * std::numbers::pi * u));
    case StenosisProfile::Gaussian:  // sigma = length / 6, so the ends are at 1 %
      return std::exp(-u * u * 18.0);
    case StenosisProfile::Flat: {  // plateau over the central 60 %, cosine ramps
      double a = std::abs(u);
      return a <= 0.3 ? 1.0 : 0.5 * (1 + std::cos(std::numbers::pi * (a - 0.3) / 0.2));
    }
  }
  return 0;
}

// Calcium occupies a sector of the plaque centred on its thickest side: a share
// `fraction` of the full angle, so that share of a concentric plaque's volume. Mixed
// plaque keeps its calcium to the central half of the stenosed length.
double calcium_cos(const Stenosis& st, const PlaqueIntensities& pi, double u) {
  switch (st.plaque) {
    case PlaqueType::NonCalcified:
      return 2;
    case PlaqueType::Calcified:
      return std::cos(std::numbers::pi * pi.calcified_fraction);
    case PlaqueType::Mixed:
      return std::abs(u) <= 0.25 ? std::cos(std::numbers::pi * pi.mixed_fraction) : 2;
  }
  return 2;
}

}  // namespace

TubeModel::TubeModel(const Scene& scene, size_t tube_index, const std::vector<uint8_t>& labels, double reach_mm)
    : tube_(&scene.tubes[tube_index]) {
  const Tube& tube = *tube_;
  const auto frames = transport_frames(tube.centreline);
  const double length = arc_length(tube.centreline);
  samples_.resize(tube.centreline.size());
  double max_radius = 0;
  for (size_t i = 0; i < samples_.size(); ++i) {
    Sample& s = samples_[i];
    s.position = tube.centreline[i];
    s.tangent = frames[i].t;
    s.s_mm = samples_.size() > 1 ? length * i / (samples_.size() - 1) : 0;  // uniform resampling
    const double f = length > 0 ? std::min(1.0, s.s_mm / length) : 0;
    s.outer_radius = tube.radius_start + f * (tube.radius_end - tube.radius_start);
    s.lumen_radius = s.outer_radius;
    s.hu = static_cast<float>(tube.hu_start + f * (tube.hu_end - tube.hu_start));
    for (const auto& seg : tube.segments)
      if (s.segment == 0 && f >= seg.from - 1e-9 && f <= seg.to + 1e-9) s.segment = static_cast<uint16_t>(seg.id);
    double strongest = 0;
    for (size_t k = 0; k < scene.stenoses.size(); ++k) {
      const Stenosis& st = scene.stenoses[k];
      if (st.vessel != tube.name) continue;
      const double u = (s.s_mm - st.at * length) / st.length_mm;
      if (std::abs(u) > 0.5) continue;
      if (s.truth == 0) s.truth = labels[k];
      const double narrowing = st.obstruction * profile_value(st.profile, u);
      if (s.stenosis >= 0 && narrowing <= strongest) continue;
      strongest = narrowing;
      s.stenosis = static_cast<int>(k);
      const double a = st.angle_deg * std::numbers::pi / 180;
      s.plaque_side = std::cos(a) * frames[i].n1 + std::sin(a) * frames[i].n2;
      s.lumen_radius = s.outer_radius * (1 - narrowing);
      s.lumen_offset = -st.eccentricity * (s.outer_radius - s.lumen_radius) * s.plaque_side;
      s.calcium_cos = calcium_cos(st, scene.plaque, u);
    }
    max_radius = std::max(max_radius, s.outer_radius);
  }

  // Coarse samples every half radius (0.5 to 5 mm) go into the grid.
  stride_ = std::clamp(static_cast<int>(0.5 * max_radius / kCentrelineStep), 10, 100);
  cell_ = max_radius + reach_mm + stride_ * kCentrelineStep;
  Vec3 lo = samples_.front().position, hi = lo;
  for (const auto& s : samples_) {
    lo = lo.cwiseMin(s.position);
    hi = hi.cwiseMax(s.position);
  }
  grid_min_ = lo.array() - cell_;
  for (int a = 0; a < 3; ++a) cells_[a] = static_cast<int>(std::ceil((hi[a] - grid_min_[a]) / cell_)) + 2;
  std::vector<std::vector<int>> own(static_cast<size_t>(cells_[0]) * cells_[1] * cells_[2]);
  for (int i = 0; i < static_cast<int>(samples_.size()); i += stride_) {
    const Vec3 c = (samples_[i].position - grid_min_) / cell_;
    own[cell_index(static_cast<int>(c.x()), static_cast<int>(c.y()), static_cast<int>(c.z()))].push_back(i);
  }
  // Each cell lists the coarse samples of its 3 x 3 x 3 neighbourhood, in sample order.
  grid_.resize(own.size());
  for (int z = 0; z < cells_[2]; ++z)
    for (int y = 0; y < cells_[1]; ++y)
      for (int x = 0; x < cells_[0]; ++x) {
        auto& list = grid_[cell_index(x, y, z)];
        for (int dz = std::max(0, z - 1); dz <= std::min(cells_[2] - 1, z + 1); ++dz)
          for (int dy = std::max(0, y - 1); dy <= std::min(cells_[1] - 1, y + 1); ++dy)
            for (int dx = std::max(0, x - 1); dx <= std::min(cells_[0] - 1, x + 1); ++dx) {
              const auto& o = own[cell_index(dx, dy, dz)];
              list.insert(list.end(), o.begin(), o.end());
            }
        std::sort(list.begin(), list.end());
      }
}

size_t TubeModel::cell_index(int x, int y, int z) const { return (static_cast<size_t>(z) * cells_[1] + y) * cells_[0] + x; }

int TubeModel::nearest_sample(const Vec3& p) const {
  const Vec3 c = (p - grid_min_) / cell_;
  const int cx = static_cast<int>(std::floor(c.x())), cy = static_cast<int>(std::floor(c.y())),
            cz = static_cast<int>(std::floor(c.z()));
  if (cx < 0 || cy < 0 || cz < 0 || cx >= cells_[0] || cy >= cells_[1] || cz >= cells_[2]) return -1;
  int best = -1;
  double best_d2 = std::numeric_limits<double>::max();
  for (int i : grid_[cell_index(cx, cy, cz)]) {
    const double d2 = (samples_[i].position - p).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = i;
  }
  if (best < 0) return -1;
  // Walk from the coarse sample along the tangent to the foot of the perpendicular
  // (exact on straight pieces), then settle on the nearest neighbour.
  const int last = static_cast<int>(samples_.size()) - 1, coarse = best;
  const double step = samples_.size() > 1 ? samples_[last].s_mm / last : kCentrelineStep;
  for (int iteration = 0; iteration < 3; ++iteration) {
    const int move = static_cast<int>(std::lround((p - samples_[best].position).dot(samples_[best].tangent) / step));
    const int next = std::clamp(best + move, std::max(0, coarse - stride_), std::min(last, coarse + stride_));
    if (next == best) break;
    best = next;
  }
  auto d2 = [&](int i) { return (samples_[i].position - p).squaredNorm(); };
  while (best > 0 && d2(best - 1) < d2(best)) --best;
  while (best < last && d2(best + 1) < d2(best)) ++best;
  return best;
}

TubeHit TubeModel::locate(const Vec3& p) const {
  TubeHit hit;
  hit.sample = nearest_sample(p);
  if (hit.sample < 0) {
    hit.lumen_depth = hit.outer_depth = -cell_;
    return hit;
  }
  const Sample& s = samples_[hit.sample];
  Vec3 q = p - s.position;
  const double along = q.dot(s.tangent);
  const bool before_start = hit.sample == 0 && along < 0;
  if (before_start && tube_->opens_from_parent) {  // a side branch ends flat at its origin
    hit.lumen_depth = hit.outer_depth = along;      // the tube is at least |along| away
    return hit;
  }
  const bool beyond_end = before_start || (hit.sample + 1 == static_cast<int>(samples_.size()) && along > 0);
  if (!beyond_end) q -= along * s.tangent;  // rounded caps at the ends
  hit.outer_depth = s.outer_radius - q.norm();
  hit.lumen_depth = s.lumen_radius - (q - s.lumen_offset).norm();
  if (hit.lumen_depth >= 0)  // closed: a boundary through a sample point counts inside
    hit.region = TubeRegion::Lumen;
  else if (hit.outer_depth >= 0)
    hit.region = q.normalized().dot(s.plaque_side) > s.calcium_cos ? TubeRegion::Calcium : TubeRegion::Plaque;
  return hit;
}

}  // namespace stenomap::phantoms
