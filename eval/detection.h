#pragma once
// The regions a map detects: connected components of {map > threshold} (strictly
// greater) with at least min_size voxels. Smaller components (specks) are dropped: they
// are neither false positives nor detections. NaN voxels are background.
#include <array>
#include <cstdint>
#include <vector>

#include "framework/volume/connectivity.h"
#include "framework/volume/run_labelling.h"
#include "framework/util/conventions.h"
#include "framework/volume/volume.h"

namespace stenomap::eval {

struct DetectionOptions {
  double threshold = kDefaultTConstrict;
  Connectivity connectivity = Connectivity::Vertex;
  int64_t min_size = 1;  // voxels
};

struct DetectedRegion {
  int id = 0;  // 1.. in raster order of the region's first voxel
  int64_t size = 0;
  float peak = 0;                         // largest map value in the region
  std::array<int64_t, 3> peak_voxel{};    // first voxel (raster order) holding the peak
  std::array<double, 3> centre_voxel{};   // mean voxel index
  std::array<double, 3> centre_mm{};      // physical point of centre_voxel
};

struct Detection {
  DetectionOptions options;
  Geometry geometry;
  Components components;
  std::vector<int> region_of_component;  // index into regions, or -1 for a dropped speck
  std::vector<DetectedRegion> regions;
  int64_t dropped_small = 0;             // components below min_size

  // The detected region holding voxel (x, y, z), or -1.
  int region_at(int64_t x, int64_t y, int64_t z) const;
};

Detection detect_regions(const Volume<float>& map, const DetectionOptions& options);

}  // namespace stenomap::eval
