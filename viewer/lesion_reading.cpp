#include "viewer/lesion_reading.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/render/cpr.h"

namespace stenomap::viewer {

render::Image render_lesion_reading(const ViewerSession& s, size_t lesion, int width, int height) {
  render::Image out(width, height, {0.08f, 0.08f, 0.09f});
  const LesionRow& l = s.lesions().at(lesion);
  const auto& points = s.branch_points(l.branch);
  const render::Rgb lesion_colour{1.0f, 0.75f, 0.1f}, text{0.85f, 0.85f, 0.85f};
  if (points.size() < 2) {
    draw_text(out, fmt::format("lesion {}: no centreline of branch {} beside lesions.json", l.id, l.branch), 8, 20, text);
    return out;
  }
  const render::CprPath path(points);
  const int label = 24, section = std::max(16, height - label - 4);
  // The CPR strip: arc along x over the width left of the cross-section.
  const int strip_w = std::max(16, width - section - 12);
  render::CprOptions o;
  o.window = s.state().window, o.level = s.state().level;
  o.pixel_mm = path.length_mm() / strip_w;
  o.half_width_mm = 0.5 * section * o.pixel_mm;
  if (s.map()) o.map = *s.map();
  const render::Image strip = render_straightened_cpr(s.intensity(), path, o);  // rows = arc
  render::Image across(strip.height, strip.width);                              // columns = arc
  for (int y = 0; y < strip.height; ++y)
    for (int x = 0; x < strip.width; ++x) std::copy_n(strip.pixel(x, y), 3, across.pixel(y, strip.width - 1 - x));
  const int top = label + std::max(0, (section - across.height) / 2);
  blit(out, across, 0, top);
  const int x0 = int(std::lround(l.start_arc_mm / o.pixel_mm)), x1 = int(std::lround(l.end_arc_mm / o.pixel_mm));
  const int xc = int(std::lround(l.centre_arc_mm / o.pixel_mm));
  for (int x : {x0, x1}) draw_line(out, x, top - 6, x, top - 1, lesion_colour);
  draw_line(out, x0, top - 1, x1, top - 1, lesion_colour);
  draw_line(out, xc, top + across.height, xc, top + across.height + 5, lesion_colour);
  draw_text(out, fmt::format("lesion {}: {:.0f} %, {:.1f} mm, MLD {:.2f} mm, {} (branch {}, {:.0f} mm)", l.id, l.degree_percent,
                             l.length_mm, l.mld_mm, l.plaque, l.branch, path.length_mm()),
            4, 14, text);
  // The cross-section at the lesion's centre, 6 mm across.
  render::CprOptions xs = o;
  xs.half_width_mm = 3.0;
  xs.pixel_mm = 2 * xs.half_width_mm / section;
  blit(out, render_cross_section(s.intensity(), path, std::clamp(l.centre_arc_mm, 0.0, path.length_mm()), xs), width - section - 4,
       label);
  return out;
}

}  // namespace stenomap::viewer
