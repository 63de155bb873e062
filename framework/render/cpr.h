#pragma once
// Curved planar reformation (CPR) of a vessel along its centreline, and the
// cross-sections orthogonal to it: the reading views of a CCTA (docs/rendering.md).
//
// The path is a polyline in the patient frame (mm). Its frame is transported along it
// (rotation-minimising: n_{k+1} = n_k - (n_k . t_{k+1}) t_{k+1}, normalised), starting
// from the unit vector orthogonal to t_0 closest to `initial_normal`, b = t x n.
// Straightened CPR: row i shows arc s_i = i * pixel_mm from the path's start (top row
// first), column j the point p(s_i) + ((j + 1/2) * pixel_mm - half_width_mm) n(s_i); the
// volume is sampled trilinearly (framework/volume/interpolate.h), grey values by a
// window/level, a [0,1] map drawn in degree_color where it reaches map_floor.
// Cross-section at arc s: the plane spanned by n(s) (columns) and b(s) (rows, top is
// +b) through p(s), half_width_mm on each side.
#include <array>
#include <optional>
#include <vector>

#include "framework/render/image.h"
#include "framework/volume/volume.h"

namespace stenomap::render {

class CprPath {
 public:
  // `initial_normal`: patient x (R to L in LPS) gives an anterior view of a vessel that
  // runs head to foot. At least 2 points.
  explicit CprPath(std::vector<std::array<double, 3>> points_mm, std::array<double, 3> initial_normal = {1, 0, 0});

  // The frame at arc s (clamped to the path): position, tangent, normal, binormal.
  struct Frame {
    std::array<double, 3> p, t, n, b;
  };
  double length_mm() const { return arc_.back(); }
  Frame frame_at(double arc_mm) const;

 private:
  std::vector<std::array<double, 3>> points_;
  std::vector<double> arc_;
  std::vector<Frame> frames_;
};

struct CprOptions {
  double half_width_mm = 6, pixel_mm = 0.2;
  double window = 800, level = 200;        // HU
  std::optional<Volume<float>> map;        // [0,1] on the volume's grid
  float map_floor = 0.02f, map_opacity = 0.35f;  // light: the narrowing stays visible under it
};

Image render_straightened_cpr(const Volume<float>& volume, const CprPath& path, const CprOptions& o);
Image render_cross_section(const Volume<float>& volume, const CprPath& path, double arc_mm, const CprOptions& o);

}  // namespace stenomap::render
