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
  std::optional<Volume<uint8_t>> selection;  // labels on the volume's grid, non-zero tinted
  Rgb selection_color{1, 0, 0};
  float selection_opacity = 0.6f;
  std::optional<std::array<int64_t, 6>> roi;  // x0,y0,z0,x1,y1,z1 voxel indices, inclusive
  Rgb roi_color{1, 0.8f, 0};
  int gap = 4;                            // pixels between panels
};

Image render_mpr(const Volume<float>& volume, const MprOptions& options);

// One plane alone, for viewers that lay out and annotate the panes themselves. Panel
// pixel (px, py) shows voxel index floor((p + 0.5) * pixel_mm / spacing) along the
// column and row axes (rows counted from the bottom when rows_up).
enum class MprPlane { Axial = 0, Coronal = 1, Sagittal = 2 };
struct MprPlaneAxes {
  int column_axis, row_axis, normal_axis;
  bool rows_up;
};
MprPlaneAxes mpr_plane_axes(MprPlane plane);
Image render_mpr_plane(const Volume<float>& volume, const MprOptions& options, MprPlane plane);

// The overlay colour of a degree S_map in [0,1]: dark green at 0 to bright green at 1.
Rgb degree_color(float s_map);

// The reading layout: the three planes side by side, each scaled to `height` pixels (its
// own pixel size: its row extent / height, so each keeps the aspect its spacing gives and
// no pane leaves black space), with orientation letters at its edges.
Image render_mpr_panes(const Volume<float>& volume, const MprOptions& options, int height);

// The patient-frame letters (LPS: L/R, P/A, S/I) at a plane's left, right, top and
// bottom edges, from the image's direction matrix (the dominant component of each
// index axis).
std::array<char, 4> orientation_letters(const Geometry& g, MprPlane plane);

// The pixel size at which the MPR views are `height` pixels high.
double mpr_pixel_for_height(const Geometry& g, int height);

}  // namespace stenomap::render
