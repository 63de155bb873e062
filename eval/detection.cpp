#include "eval/detection.h"

#include <limits>

namespace stenomap::eval {

namespace {

struct RegionSums {
  double x = 0, y = 0, z = 0;
  float peak = -std::numeric_limits<float>::infinity();
  std::array<int64_t, 3> peak_voxel{};
};

// Per-component voxel-index sums and peak, visiting runs in raster order so the peak
// voxel is the first one holding the maximum.
std::vector<RegionSums> region_sums(const Volume<float>& map, const Components& c) {
  std::vector<RegionSums> sums(c.count());
  const RunImage& r = c.runs;
  for (int64_t z = 0; z < r.size[2]; ++z)
    for (int64_t y = 0; y < r.size[1]; ++y) {
      const int64_t row = r.row(y, z);
      for (uint64_t i = r.row_start[row]; i < r.row_start[row + 1]; ++i) {
        const Run& run = r.runs[i];
        RegionSums& s = sums[c.run_component[i]];
        const double n = run.x_end - run.x_begin;
        s.x += (run.x_begin + run.x_end - 1) * n / 2;
        s.y += y * n;
        s.z += z * n;
        const float* line = map.data() + map.index(0, y, z);
        for (int32_t x = run.x_begin; x < run.x_end; ++x)
          if (line[x] > s.peak) {
            s.peak = line[x];
            s.peak_voxel = {x, y, z};
          }
      }
    }
  return sums;
}

}  // namespace

Detection detect_regions(const Volume<float>& map, const DetectionOptions& options) {
  Detection d;
  d.options = options;
  d.geometry = map.geometry();
  const float t = static_cast<float>(options.threshold);
  d.components = label_components(extract_runs(map, [t](float v) -> uint16_t { return v > t; }), options.connectivity);
  const std::vector<RegionSums> sums = region_sums(map, d.components);
  d.region_of_component.assign(d.components.count(), -1);
  for (size_t c = 0; c < d.components.count(); ++c) {
    const int64_t n = d.components.sizes[c];
    if (n < options.min_size) {
      ++d.dropped_small;
      continue;
    }
    DetectedRegion r;
    r.id = static_cast<int>(d.regions.size()) + 1;
    r.size = n;
    r.peak = sums[c].peak;
    r.peak_voxel = sums[c].peak_voxel;
    r.centre_voxel = {sums[c].x / n, sums[c].y / n, sums[c].z / n};
    r.centre_mm = d.geometry.to_physical(r.centre_voxel);
    d.region_of_component[c] = static_cast<int>(d.regions.size());
    d.regions.push_back(r);
  }
  return d;
}

int Detection::region_at(int64_t x, int64_t y, int64_t z) const {
  auto c = components.component_at(x, y, z);
  return c ? region_of_component[*c] : -1;
}

}  // namespace stenomap::eval
