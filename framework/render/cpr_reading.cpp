#include "framework/render/cpr_reading.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/util/error.h"

namespace stenomap::render {
namespace {

constexpr Rgb kLesionColour{1.0f, 0.25f, 0.2f}, kText{1, 1, 1}, kReference{0.4f, 0.8f, 1.0f};

}  // namespace

std::vector<int> chosen_branches(const LesionReading& r, const std::string& which, const std::string& what) {
  std::vector<int> ids;
  for (const auto& b : r.branches)
    if (b.points_mm.size() >= 2 && (which == "all" || which == std::to_string(b.id))) ids.push_back(b.id);
  if (ids.empty())
    throw usage_error(what, fmt::format("expected all or a branch id of the lesions file (0..{}), got {}",
                                        r.branches.empty() ? 0 : r.branches.size() - 1, which));
  return ids;
}

Image render_cpr_montage(const Volume<float>& volume, const LesionReading& reading, const std::vector<int>& ids,
                         const CprOptions& o) {
  const CprOptions xs_options = [&] {
    CprOptions x = o;
    x.half_width_mm = std::min(o.half_width_mm, 4.0);
    x.pixel_mm = 2 * x.half_width_mm / 48;  // 48 x 48 pixels
    return x;
  }();
  const int header = 24, gap = 8, xs = 48;
  const int annotation = gap + 3 * (xs + 2) + 68;  // beside a lesion: three cross-sections and its label

  // One column per branch: its CPR strip, then, beside each lesion, its cross-sections
  // (proximal reference, centre, distal reference) and its label.
  std::vector<Image> strips;
  std::vector<std::vector<std::pair<int, std::vector<Image>>>> beside(ids.size());
  int height = 0, width = gap;
  for (size_t n = 0; n < ids.size(); ++n) {
    const ProfileBranch& b = reading.branches[ids[n]];
    const CprPath path(b.points_mm);
    Image strip = render_straightened_cpr(volume, path, o);
    bool has_lesion = false;
    for (const auto& l : reading.lesions) {
      if (l.value("branch", -1) != b.id) continue;
      has_lesion = true;
      const double s0 = l.value("start_arc_mm", 0.0), s1 = l.value("end_arc_mm", 0.0);
      const int y0 = static_cast<int>(std::lround(s0 / o.pixel_mm)), y1 = static_cast<int>(std::lround(s1 / o.pixel_mm));
      for (int y : {y0, y1}) {  // ticks at the lesion's ends on both edges of the strip
        draw_line(strip, 0, y, 6, y, kLesionColour);
        draw_line(strip, strip.width - 7, y, strip.width - 1, y, kLesionColour);
      }
      draw_line(strip, 0, y0, 0, y1, kLesionColour);
      draw_line(strip, strip.width - 1, y0, strip.width - 1, y1, kLesionColour);
      // The lesion's centre: as the detector placed it (its most severe point); files
      // from before centre_arc_mm was written: the point of minimal diameter.
      double centre = 0.5 * (s0 + s1), best = INFINITY;
      if (l.contains("centre_arc_mm")) centre = l.value("centre_arc_mm", centre);
      else
        for (size_t k = 0; k < b.arc_mm.size(); ++k)
          if (b.arc_mm[k] >= s0 && b.arc_mm[k] <= s1 && std::isfinite(b.diameter_mm[k]) && b.diameter_mm[k] < best)
            best = b.diameter_mm[k], centre = b.arc_mm[k];
      std::vector<Image> views;
      for (double s : {s0 - 2.0, centre, s1 + 2.0}) views.push_back(render_cross_section(volume, path, std::clamp(s, 0.0, path.length_mm()), xs_options));
      beside[n].push_back({static_cast<int>(std::lround(centre / o.pixel_mm)), std::move(views)});
    }
    const int column = strip.width + (has_lesion ? annotation : 0);
    width += column + gap;
    height = std::max(height, strip.height);
    strips.push_back(std::move(strip));
  }
  Image canvas(width, header + height + xs + gap);
  int x = gap;
  for (size_t n = 0; n < ids.size(); ++n) {
    const Image& strip = strips[n];
    draw_text(canvas, fmt::format("branch {}", ids[n]), x, 16, kText);
    blit(canvas, strip, x, header);
    int extra = 0;
    size_t lesion = 0;
    for (const auto& l : reading.lesions) {
      if (l.value("branch", -1) != ids[n]) continue;
      const auto& [row, views] = beside[n][lesion++];
      const int top = std::clamp(header + row - xs / 2, header, header + height);
      int vx = x + strip.width + gap;
      for (size_t v = 0; v < views.size(); ++v) {
        blit(canvas, views[v], vx, top);
        if (v != 1) draw_text(canvas, "ref", vx + 2, top + xs - 4, kReference, 0.3);
        vx += xs + 2;
      }
      draw_line(canvas, x + strip.width, header + row, x + strip.width + gap - 1, header + row, kLesionColour);
      draw_text(canvas, fmt::format("L{} {:.0f}%", l.value("id", 0), l.value("degree_percent", 0.0)), vx + 2, top + 14,
                kLesionColour);
      draw_text(canvas, l.value("plaque", std::string()), vx + 2, top + 30, kText, 0.35);
      extra = annotation;
    }
    x += strip.width + extra + gap;
  }
  return canvas;
}

}  // namespace stenomap::render
