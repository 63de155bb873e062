#pragma once
// Qualitative figures: panels (ray-cast renderings or MPR views) side by side with a
// caption under each and a title on top, described by a YAML file:
//
//   title: "Figure 3.6-like: opacity modulation"
//   panel_size: [320, 320]      # rendering panels, pixels
//   backend: cpu                # gl | cpu, for every rendering panel
//   panels:
//     - caption: "(a) delta = 1.0"
//       kind: render            # render (default) | mpr
//       volume: three_stenoses/volume.mha   # relative to --data
//       volume_is_map: false                # true: the volume is a [0,1] map (8-bit 0..255 read as [0,1])
//       map: three_stenoses/map.mha         # stenosis map, [0,1] float or 8-bit
//       tf: ../tf/ccta_coronary.json        # ParaView preset, relative to the YAML file
//       strategy: stenosis                  # a registered tf plugin
//       set: {delta: 1.0, t_constrict: 0.3} # its parameters
//       camera: [0, 20, 1.0]                # azimuth, elevation (degrees), zoom
//       look_at: [16, 16, 16]               # mm from the volume's first corner (default: its centre)
//       perspective: false
//       background: [0, 0, 0]
//       clip: [0, 0, 0, 1, 1, 1]            # fractions of the extent
//       step: 0.5                           # voxels
//     - caption: "(b) central slices"
//       kind: mpr                           # scaled to the panel height
//       volume: three_stenoses/volume.mha
//       map: three_stenoses/map.mha
//       at: [32, 32, 32]                    # voxel index (default: the centre)
//       window: 800
//       level: 200
//       roi: [10, 10, 10, 20, 20, 20]       # voxel indices, inclusive
//
// Errors name the file, the line and the key.
#include <string>

#include "framework/render/renderer.h"

namespace stenomap::render {

struct FigureRun {
  std::string data_dir = ".";              // where volume and map paths start
  std::optional<Backend> backend;          // overrides the file's backend
};

// Renders the figure to <out_dir>/<name of the YAML file>.png, with <...>.png.json
// holding the captions and the provenance, and returns the PNG's path.
std::string render_figure(const std::string& yaml_path, const std::string& out_dir, const FigureRun& run);

// Panels side by side on a black canvas, each with its caption under it, a title on top.
Image compose_panels(const std::vector<Image>& panels, const std::vector<std::string>& captions, const std::string& title);

}  // namespace stenomap::render
