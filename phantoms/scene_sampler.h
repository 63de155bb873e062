#pragma once
// The scene as a function of a physical point: its HU value, whether the point is in
// the lumen of a vessel of interest, its truth label and segment id, and how far the
// nearest tissue boundary is (to decide where partial volume needs supersampling).
//
// Layers, each painted over the previous: background fat, the heart shell (myocardium,
// blood cavity), blobs, then tubes; within the tubes lumen wins over calcium over
// plaque, and among lumens the deepest. The lumen of a neighbour tube (aorta) is not
// part of a vessel of interest, so an ostium inside the aorta is not labelled.
#include <cstdint>
#include <vector>

#include "phantoms/scene.h"
#include "phantoms/tube_model.h"

namespace stenomap::phantoms {

struct PointSample {
  float hu = 0;
  bool vessel_lumen = false;   // in the lumen of a vessel of interest
  uint8_t truth = 0;           // significant stenosis label
  uint16_t segment = 0;        // segment id of the vessel of interest around the point
  int plaque_of = -1;          // the stenosis whose plaque the point is in, or -1
  bool calcium = false;
  double boundary_mm = 1e9;    // distance to the nearest boundary (approximate for blobs)
};

class SceneSampler {
 public:
  // `reach_mm`: boundary distances are exact up to this far outside a tube.
  SceneSampler(const Scene& scene, double reach_mm);
  PointSample at(const Vec3& p) const;
  const std::vector<uint8_t>& labels() const { return labels_; }  // per scene stenosis
  const std::vector<TubeModel>& tubes() const { return tubes_; }

 private:
  // Background, heart shell and blobs at p; lowers boundary_mm to their nearest boundary.
  double tissue_at(const Vec3& p, double& boundary_mm) const;
  double region_hu(TubeRegion region, const TubeModel::Sample& s, double tissue_hu) const;
  const Scene& scene_;
  std::vector<uint8_t> labels_;
  std::vector<TubeModel> tubes_;
};

}  // namespace stenomap::phantoms
