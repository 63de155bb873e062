#pragma once
// The truth regions of a label volume (0 = background), prepared once and reused for
// every map scored against it (a threshold sweep scores many maps against one truth).
//
// A truth region is either every voxel of one label value (mode `labels`, the default:
// the phantom writes one label per stenosis) or one connected component of voxels of
// equal label (mode `components`, for binary masks holding several stenoses).
//
// Touching with a tolerance: a detected region touches a truth region when one of its
// voxels lies within tolerance_mm of a voxel of the truth region (Euclidean distance of
// voxel centres in mm, spacing honoured); tolerance 0 means sharing a voxel. The
// truth region is dilated once by the ball of that radius (stamped from its boundary
// voxels, which is exact: the nearest region voxel to an outside voxel is always on the
// boundary).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/volume/connectivity.h"
#include "eval/detection.h"
#include "framework/volume/volume.h"

namespace stenomap::eval {

enum class TruthRegionMode { Labels, Components };
TruthRegionMode truth_region_mode_from_string(const std::string& s);  // "labels" or "components"
const char* to_string(TruthRegionMode m);

struct TruthRegion {
  int label = 0;  // the label value of its voxels
  int64_t size = 0;
  std::array<double, 3> centre_voxel{};
  std::array<double, 3> centre_mm{};
};

class RegionTruth {
 public:
  // `connectivity` matters only for TruthRegionMode::Components.
  RegionTruth(const Volume<uint8_t>& truth, double tolerance_mm, TruthRegionMode mode = TruthRegionMode::Labels,
              Connectivity connectivity = Connectivity::Vertex);

  const std::vector<TruthRegion>& regions() const { return regions_; }
  const Geometry& geometry() const { return geometry_; }
  double tolerance_mm() const { return tolerance_mm_; }
  TruthRegionMode mode() const { return mode_; }
  // Indices (into d.regions, ascending) of the detected regions touching truth region k.
  std::vector<int> touching(size_t k, const Detection& d) const;

  // Voxels [x_begin, x_end) of one row.
  struct Span {
    int64_t row;
    int32_t x_begin, x_end;
  };

 private:
  Geometry geometry_;
  double tolerance_mm_;
  TruthRegionMode mode_;
  std::vector<TruthRegion> regions_;
  std::vector<std::vector<Span>> reach_;  // per region: the voxels within tolerance
};

}  // namespace stenomap::eval
