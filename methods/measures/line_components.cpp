#include "methods/measures/line_components.h"

#include "framework/volume/run_labelling.h"

namespace stenomap {

// On runs (framework/volume/run_labelling): the line mask is sparse, so labelling its
// runs costs a fraction of a label volume's 4 bytes per voxel (ITK's filter pair wrote
// two, 0.8 s of a 512x512x300 map).
void remove_small_components(Volume<uint8_t>& mask, int64_t min_voxels) {
  if (min_voxels <= 1 || mask.empty()) return;
  const Components c = label_components(extract_runs(mask, [](uint8_t v) -> uint16_t { return v != 0; }), Connectivity::Vertex);
  const RunImage& r = c.runs;
  const int64_t ny = r.size[1], nz = r.size[2];
  for (int64_t z = 0; z < nz; ++z)
    for (int64_t y = 0; y < ny; ++y) {
      const int64_t row = r.row(y, z);
      uint8_t* line = mask.data() + mask.index(0, y, z);
      for (uint64_t i = r.row_start[row]; i < r.row_start[row + 1]; ++i) {
        const Run& run = r.runs[i];
        const uint8_t keep = c.sizes[c.run_component[i]] >= min_voxels;
        for (int32_t x = run.x_begin; x < run.x_end; ++x) line[x] = keep;
      }
    }
}

}  // namespace stenomap
