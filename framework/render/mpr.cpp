#include "framework/render/mpr.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/render/camera.h"
#include "framework/util/error.h"

namespace stenomap::render {
namespace {

// One slice: which volume axes run along the panel's columns and rows, and whether rows
// count up (z up) or down.
using SlicePlane = MprPlaneAxes;

constexpr SlicePlane planes[3] = {{0, 1, 2, false}, {0, 2, 1, true}, {1, 2, 0, true}};

int panel_pixels(const Geometry& g, int axis, double pixel_mm) {
  return std::max(1, static_cast<int>(std::lround(g.size[axis] * g.spacing[axis] / pixel_mm)));
}

// The voxel index along `axis` under panel pixel p (nearest voxel at the pixel centre).
int64_t voxel_under(const Geometry& g, int axis, int p, double pixel_mm) {
  return std::clamp<int64_t>(static_cast<int64_t>(std::floor((p + 0.5) * pixel_mm / g.spacing[axis])), 0, g.size[axis] - 1);
}

Rgb blend(Rgb a, Rgb b, float t) { return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)}; }

bool in_roi(const std::array<int64_t, 6>& roi, const std::array<int64_t, 3>& voxel) {
  for (int a = 0; a < 3; ++a)
    if (voxel[a] < roi[a] || voxel[a] > roi[3 + a]) return false;
  return true;
}

void draw_slice(Image& out, int x0, const Volume<float>& v, const MprOptions& o, const std::array<int64_t, 3>& at,
                const SlicePlane& p, double pixel_mm) {
  const Geometry& g = v.geometry();
  const int w = panel_pixels(g, p.column_axis, pixel_mm), h = panel_pixels(g, p.row_axis, pixel_mm);
  const float lo = float(o.level - o.window / 2), width = float(o.window);
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      int row = p.rows_up ? h - 1 - py : py;
      auto voxel_at = [&](int col_pixel, int row_pixel) {
        std::array<int64_t, 3> idx = at;
        idx[p.column_axis] = voxel_under(g, p.column_axis, col_pixel, pixel_mm);
        idx[p.row_axis] = voxel_under(g, p.row_axis, row_pixel, pixel_mm);
        return idx;
      };
      auto idx = voxel_at(px, row);
      float grey = std::clamp((v(idx[0], idx[1], idx[2]) - lo) / width, 0.0f, 1.0f);
      Rgb c{grey, grey, grey};
      if (o.map) {
        float degree = (*o.map)(idx[0], idx[1], idx[2]);
        if (o.map_style == MprOptions::MapStyle::Tint) c = blend(c, o.map_color, o.map_opacity * degree);
        else if (degree >= o.map_floor) c = blend(c, degree_color(degree), o.map_opacity);
      }
      if (o.selection && (*o.selection)(idx[0], idx[1], idx[2])) c = blend(c, o.selection_color, o.selection_opacity);
      if (o.roi) {
        auto inside = [&](int col_pixel, int row_pixel) {
          return col_pixel >= 0 && col_pixel < w && row_pixel >= 0 && row_pixel < h &&
                 in_roi(*o.roi, voxel_at(col_pixel, row_pixel));
        };
        if (inside(px, row) && !(inside(px - 1, row) && inside(px + 1, row) && inside(px, row - 1) && inside(px, row + 1)))
          c = o.roi_color;
      }
      out.set(x0 + px, py, c);
    }
}

// Checks the options and returns the slice position with -1 replaced by the centre.
std::array<int64_t, 3> checked_position(const Volume<float>& volume, const MprOptions& o) {
  const Geometry& g = volume.geometry();
  if (volume.empty()) throw usage_error("mpr", "the volume is empty");
  if (o.map && o.map->geometry().size != g.size) throw usage_error("--map", "expected a map on the volume's grid");
  if (o.selection && o.selection->geometry().size != g.size)
    throw usage_error("selection", "expected a selection on the volume's grid");
  if (!(o.window > 0)) throw usage_error("--window", "expected a window width > 0 HU");
  std::array<int64_t, 3> at = o.at;
  for (int a = 0; a < 3; ++a) {
    if (at[a] < 0) at[a] = g.size[a] / 2;
    if (at[a] >= g.size[a])
      throw usage_error("--at", fmt::format("voxel {} is outside the volume ({})", at[a], g.describe()));
  }
  return at;
}

double pixel_size(const Geometry& g, const MprOptions& o) {
  return o.pixel_mm > 0 ? o.pixel_mm : std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
}

}  // namespace

Rgb degree_color(float s) {
  s = std::clamp(s, 0.0f, 1.0f);
  return {0.6f * s, 0.35f + 0.65f * s, 0.3f * s};
}

double mpr_pixel_for_height(const Geometry& g, int height) {
  double mm = 0;
  for (const auto& p : planes) mm = std::max(mm, g.size[p.row_axis] * g.spacing[p.row_axis]);
  return mm / std::max(1, height);
}

MprPlaneAxes mpr_plane_axes(MprPlane plane) { return planes[int(plane)]; }

Image render_mpr_plane(const Volume<float>& volume, const MprOptions& o, MprPlane plane) {
  const std::array<int64_t, 3> at = checked_position(volume, o);
  const Geometry& g = volume.geometry();
  const double pixel_mm = pixel_size(g, o);
  const SlicePlane& p = planes[int(plane)];
  Image out(panel_pixels(g, p.column_axis, pixel_mm), panel_pixels(g, p.row_axis, pixel_mm));
  draw_slice(out, 0, volume, o, at, p, pixel_mm);
  return out;
}

Image render_mpr(const Volume<float>& volume, const MprOptions& o) {
  const Geometry& g = volume.geometry();
  const std::array<int64_t, 3> at = checked_position(volume, o);
  const double pixel_mm = pixel_size(g, o);
  int width = 0, height = 0;
  for (const auto& p : planes) {
    width += panel_pixels(g, p.column_axis, pixel_mm);
    height = std::max(height, panel_pixels(g, p.row_axis, pixel_mm));
  }
  Image out(width + 2 * o.gap, height);
  int x0 = 0;
  for (const auto& p : planes) {
    draw_slice(out, x0, volume, o, at, p, pixel_mm);
    x0 += panel_pixels(g, p.column_axis, pixel_mm) + o.gap;
  }
  return out;
}

std::array<char, 4> orientation_letters(const Geometry& g, MprPlane plane) {
  const std::array<double, 9> d = orthonormal_direction(g);
  // The letter a patient-frame direction points to (LPS): +x L, +y P, +z S.
  auto letter = [&](int axis, double sign) {
    int k = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(d[3 * c + axis]) > std::abs(d[3 * k + axis])) k = c;
    const bool positive = d[3 * k + axis] * sign > 0;
    return "LPS"[k] * positive + "RAI"[k] * !positive;
  };
  const SlicePlane& p = planes[int(plane)];
  const char right = static_cast<char>(letter(p.column_axis, +1)), left = static_cast<char>(letter(p.column_axis, -1));
  // Rows up: the top row shows the far end of the row axis; rows down: its start.
  const char top = static_cast<char>(letter(p.row_axis, p.rows_up ? +1 : -1));
  const char bottom = static_cast<char>(letter(p.row_axis, p.rows_up ? -1 : +1));
  return {left, right, top, bottom};
}

Image render_mpr_panes(const Volume<float>& volume, const MprOptions& o, int height) {
  if (height < 16) throw usage_error("--height", "expected a pane height of at least 16 pixels");
  const Geometry& g = volume.geometry();
  std::vector<Image> panes;
  int width = 0;
  for (int k = 0; k < 3; ++k) {
    const SlicePlane& p = planes[k];
    MprOptions po = o;
    po.pixel_mm = g.size[p.row_axis] * g.spacing[p.row_axis] / height;
    panes.push_back(render_mpr_plane(volume, po, MprPlane(k)));
    width += panes.back().width + (k ? o.gap : 0);
  }
  Image out(width, height);
  int x = 0;
  for (int k = 0; k < 3; ++k) {
    Image& pane = panes[k];
    const auto l = orientation_letters(g, MprPlane(k));
    const Rgb yellow{1, 0.85f, 0.2f};
    const int w = pane.width, h = pane.height;
    draw_text(pane, std::string(1, l[0]), 3, h / 2 + 5, yellow);
    draw_text(pane, std::string(1, l[1]), w - 12, h / 2 + 5, yellow);
    draw_text(pane, std::string(1, l[2]), w / 2 - 4, 14, yellow);
    draw_text(pane, std::string(1, l[3]), w / 2 - 4, h - 4, yellow);
    blit(out, pane, x, 0);
    x += w + o.gap;
  }
  return out;
}

}  // namespace stenomap::render
