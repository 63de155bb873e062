#pragma once
// Connected-component labelling on runs: each image row (fixed y, z) is stored as runs
// of voxels of equal non-zero class; runs in neighbouring rows are joined with a
// union-find. Memory and time grow with the number of runs, not of voxels, and no
// label volume is needed (component_at() looks a voxel up by binary search).
//
// One labeller serves 6, 18 and 26 connectivity: a run joins the runs of the rows
// (y-1, z), (y, z-1) and, for 18 and 26, (y-1, z-1), (y+1, z-1) when their x ranges
// overlap, widened by one voxel where the connectivity allows a diagonal step in x.
#include <oneapi/tbb/parallel_for.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "framework/volume/connectivity.h"
#include "framework/volume/volume.h"

namespace stenomap {

// Voxels [x_begin, x_end) of one row, all of class `value` (> 0).
struct Run {
  int32_t x_begin, x_end;
  uint16_t value;
};

struct RunImage {
  std::array<int64_t, 3> size{0, 0, 0};
  std::vector<Run> runs;            // rows in raster order (y fastest, then z), runs sorted by x
  std::vector<uint64_t> row_start;  // ny*nz+1 entries: row r holds runs [row_start[r], row_start[r+1])

  int64_t row(int64_t y, int64_t z) const { return y + size[1] * z; }
};

// The runs of `classify(voxel)` (a uint16_t class, 0 = background), slices in parallel.
template <class T, class Classify>
RunImage extract_runs(const Volume<T>& v, Classify classify) {
  RunImage r;
  r.size = v.geometry().size;
  const int64_t nx = v.nx(), ny = v.ny(), nz = v.nz();
  std::vector<std::vector<Run>> slice_runs(static_cast<size_t>(nz));
  std::vector<uint32_t> row_count(static_cast<size_t>(ny * nz), 0);
  tbb::parallel_for(int64_t{0}, nz, [&](int64_t z) {
    auto& out = slice_runs[static_cast<size_t>(z)];
    for (int64_t y = 0; y < ny; ++y) {
      const T* line = v.data() + v.index(0, y, z);
      const size_t before = out.size();
      for (int64_t x = 0; x < nx;) {
        const uint16_t c = classify(line[x]);
        if (!c) {
          ++x;
          continue;
        }
        const int64_t begin = x;
        while (x < nx && classify(line[x]) == c) ++x;
        out.push_back({static_cast<int32_t>(begin), static_cast<int32_t>(x), c});
      }
      row_count[static_cast<size_t>(y + ny * z)] = static_cast<uint32_t>(out.size() - before);
    }
  });
  r.row_start.assign(row_count.size() + 1, 0);
  for (size_t i = 0; i < row_count.size(); ++i) r.row_start[i + 1] = r.row_start[i] + row_count[i];
  r.runs.reserve(r.row_start.back());
  for (auto& s : slice_runs) r.runs.insert(r.runs.end(), s.begin(), s.end());
  return r;
}

// Components of a run image: runs of equal class that touch under the connectivity.
struct Components {
  RunImage runs;
  std::vector<uint32_t> run_component;  // per run; components are numbered 0.. in raster order of their first voxel
  std::vector<int64_t> sizes;           // voxels per component

  size_t count() const { return sizes.size(); }
  // The component holding voxel (x, y, z), or none for background.
  std::optional<uint32_t> component_at(int64_t x, int64_t y, int64_t z) const;
  // A label volume (0 = background, component + 1) on `g`, for tests and inspection.
  Volume<uint32_t> label_volume(const Geometry& g) const;
};

Components label_components(RunImage runs, Connectivity c);

}  // namespace stenomap
