#pragma once
// Multi-planar reformation: axial, coronal and sagittal slices through one voxel, side
// by side, each at the same physical scale (one pixel = `pixel_mm`), grey values by a
// window/level, a [0,1] map as a coloured overlay, and an optional ROI box outline.
// Overlay styles: Tint blends map_color in with opacity map_opacity * S_map (selections,
// any map); Degree draws voxels with S_map >= map_floor in green, brighter for a higher
// degree (the stenosis map, as in Figure 3.5c).
//   axial:    x to the right, y down        (slice z = at.z)
//   coronal:  x to the right, z up          (slice y = at.y)
//   sagittal: y to the right, z up          (slice x = at.x)
#include <array>
#include <optional>

#include "framework/render/image.h"
#include "framework/render/number_list.h"
#include "framework/volume/volume.h"

namespace stenomap::render {

struct MprOptions {
  std::array<int64_t, 3> at{-1, -1, -1};  // voxel index; -1 on an axis: the centre
  double window = 800, level = 200;       // HU
  double pixel_mm = 0;                    // 0: the smallest spacing
  std::optional<Volume<float>> map;       // [0,1] on the volume's grid
  enum class MapStyle { Tint, Degree } map_style = MapStyle::Tint;
  Rgb map_color{0, 1, 0};                 // Tint
  float map_opacity = 0.9f;
  float map_floor = 0.02f;                // Degree: S_map below this is not drawn
  std::optional<std::array<int64_t, 6>> roi;  // x0,y0,z0,x1,y1,z1 voxel indices, inclusive
  Rgb roi_color{1, 0.8f, 0};
  int gap = 4;                            // pixels between panels
};

Image render_mpr(const Volume<float>& volume, const MprOptions& options);

// The overlay colour of a degree S_map in [0,1]: dark green at 0 to bright green at 1.
Rgb degree_color(float s_map);

// The pixel size at which the MPR views are `height` pixels high.
double mpr_pixel_for_height(const Geometry& g, int height);

}  // namespace stenomap::render
