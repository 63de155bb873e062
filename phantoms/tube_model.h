#pragma once
// A tube of the scene prepared for sampling: per centreline sample its frame, reference
// (outer) radius, lumen radius and offset in a stenosis, plaque side, lumen HU, truth
// label and segment id; and a coarse spatial grid that finds the nearest centreline
// sample of a point quickly.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "phantoms/scene.h"

namespace stenomap::phantoms {

enum class TubeRegion { Outside = 0, Plaque = 1, Calcium = 2, Lumen = 3 };

// Where a point lies relative to the tube, with the distances to its two boundaries.
struct TubeHit {
  int sample = -1;
  TubeRegion region = TubeRegion::Outside;
  double lumen_depth = 0;  // lumen radius minus distance to the lumen centre (> 0 inside)
  double outer_depth = 0;  // reference radius minus distance to the centreline (> 0 inside)
};

class TubeModel {
 public:
  struct Sample {
    Vec3 position, tangent;
    double s_mm = 0;
    double outer_radius = 0, lumen_radius = 0;
    Vec3 lumen_offset{0, 0, 0};  // lumen centre minus centreline, in the normal plane
    Vec3 plaque_side{0, 0, 0};   // unit; the plaque's thickest direction in a stenosis
    double calcium_cos = 2;      // calcium where cos(angle to plaque_side) exceeds it
    int stenosis = -1;           // index into the scene's stenoses, or -1
    uint8_t truth = 0;           // label of the significant stenosis covering it
    uint16_t segment = 0;
    float hu = 0;
  };

  // `labels[i]` is the truth label of scene stenosis i (0 when not significant).
  // `reach_mm`: how far outside the outer radius points are still located.
  TubeModel(const Scene& scene, size_t tube_index, const std::vector<uint8_t>& labels, double reach_mm);

  TubeHit locate(const Vec3& p) const;
  const Sample& sample(int i) const { return samples_[i]; }
  const Tube& tube() const { return *tube_; }

 private:
  int nearest_sample(const Vec3& p) const;
  size_t cell_index(int x, int y, int z) const;
  const Tube* tube_;
  std::vector<Sample> samples_;
  // Grid over the tube's bounding box, cells of reach size: per cell, the every-stride_-th
  // samples in it and its 26 neighbours.
  Vec3 grid_min_;
  int stride_ = 10;
  double cell_ = 1;
  std::array<int, 3> cells_{0, 0, 0};
  std::vector<std::vector<int>> grid_;
};

}  // namespace stenomap::phantoms
