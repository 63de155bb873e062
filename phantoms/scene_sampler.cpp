#include "phantoms/scene_sampler.h"

#include <algorithm>
#include <cmath>

namespace stenomap::phantoms {

namespace {

std::vector<uint8_t> significant_labels(const Scene& scene) {
  std::vector<uint8_t> labels;
  uint8_t next = 1;
  for (const auto& st : scene.stenoses) labels.push_back(st.obstruction >= kSignificantObstruction ? next++ : 0);
  return labels;
}

}  // namespace

SceneSampler::SceneSampler(const Scene& scene, double reach_mm) : scene_(scene), labels_(significant_labels(scene)) {
  for (size_t i = 0; i < scene.tubes.size(); ++i) tubes_.emplace_back(scene, i, labels_, reach_mm);
}

double SceneSampler::tissue_at(const Vec3& p, double& boundary_mm) const {
  double hu = scene_.background_hu;
  if (const auto& h = scene_.heart) {
    const double rho = (p - h->centre).norm(), inner = h->radius_mm - h->wall_mm;
    if (rho < inner)
      hu = h->cavity_hu;
    else if (rho < h->radius_mm)
      hu = h->myocardium_hu;
    boundary_mm = std::min({boundary_mm, std::abs(rho - h->radius_mm), std::abs(rho - inner)});
  }
  for (const auto& b : scene_.blobs) {
    // Signed distance of an ellipsoid, approximated by the scaled radial level set.
    const double e = ((p - b.centre).array() / b.radii.array()).matrix().norm();
    if (e < 1) hu = b.hu;
    boundary_mm = std::min(boundary_mm, std::abs(e - 1) * b.radii.minCoeff());
  }
  return hu;
}

double SceneSampler::region_hu(TubeRegion region, const TubeModel::Sample& s, double tissue_hu) const {
  switch (region) {
    case TubeRegion::Lumen:
      return s.hu;
    case TubeRegion::Calcium:
      return scene_.plaque.calcium_hu;
    case TubeRegion::Plaque:
      return scene_.plaque.noncalcified_hu;
    case TubeRegion::Outside:
      break;
  }
  return tissue_hu;
}

PointSample SceneSampler::at(const Vec3& p) const {
  PointSample out;
  const double tissue = tissue_at(p, out.boundary_mm);
  TubeRegion best = TubeRegion::Outside;
  double best_depth = 0, best_interest_depth = 0;
  const TubeModel::Sample* best_sample = nullptr;
  bool neighbour_lumen = false;
  for (const auto& tube : tubes_) {
    const TubeHit hit = tube.locate(p);
    if (hit.sample < 0) continue;
    const auto& s = tube.sample(hit.sample);
    out.boundary_mm = std::min({out.boundary_mm, std::abs(hit.outer_depth), std::abs(hit.lumen_depth)});
    const bool interest = tube.tube().of_interest;
    if (hit.region == TubeRegion::Lumen) (interest ? out.vessel_lumen : neighbour_lumen) = true;
    if (interest && hit.outer_depth > best_interest_depth) {  // labels: the vessel of interest around p
      best_interest_depth = hit.outer_depth;
      out.truth = s.truth;
      out.segment = s.segment;
    }
    const double depth = hit.region == TubeRegion::Lumen ? hit.lumen_depth : hit.outer_depth;
    if (hit.region > best || (hit.region == best && best != TubeRegion::Outside && depth > best_depth)) {
      best = hit.region;
      best_depth = depth;
      best_sample = &s;
    }
  }
  out.hu = static_cast<float>(best_sample ? region_hu(best, *best_sample, tissue) : tissue);
  if (best == TubeRegion::Plaque || best == TubeRegion::Calcium) {
    out.plaque_of = best_sample->stenosis;
    out.calcium = best == TubeRegion::Calcium;
  }
  if (neighbour_lumen) {  // inside the aorta: not part of a vessel of interest
    out.vessel_lumen = false;
    out.truth = 0;
    out.segment = 0;
  }
  return out;
}

}  // namespace stenomap::phantoms
