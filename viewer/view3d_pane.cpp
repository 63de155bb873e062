// The 3D pane: the ray-cast image, orbit (left drag), pan (right or middle drag, or
// shift + left), zoom (wheel). While the mouse is over a slice pane, the crosshair and
// the ROI cube are drawn over the 3D view.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/render/camera.h"
#include "viewer/viewer_ui.h"

namespace stenomap::viewer {
namespace {

using render::Vec3;

float dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Window position of a point (mm, volume frame) in the 3D pane; false when behind the eye.
bool project(const render::RayFrame& f, const Rect& r, const Vec3& p, ImVec2& out) {
  Vec3 d{p[0] - f.eye[0], p[1] - f.eye[1], p[2] - f.eye[2]};
  float u = dot(d, f.right), v = dot(d, f.up);
  if (f.perspective) {
    float depth = dot(d, f.forward);
    if (depth <= 0) return false;
    u /= depth;
    v /= depth;
  }
  u /= f.half_height;
  v /= f.half_height;
  out = ImVec2(r.x + (u / f.aspect + 1) * 0.5f * r.w, r.y + (1 - v) * 0.5f * r.h);
  return true;
}

}  // namespace

void draw_view3d(ViewerUi& ui) {
  const Rect& r = ui.layout.view3d;
  begin_pane("##view3d", r);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (!ui.view3d.empty()) draw->AddImage(ui.view3d.id(), r.min(), r.max());

  ImGui::SetCursorScreenPos(r.min());
  ImGui::InvisibleButton("view3d", ImVec2(float(r.w), float(r.h)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  ImGuiIO& io = ImGui::GetIO();
  render::ViewSettings& view = ui.session.view();
  const Geometry& g = ui.session.intensity().geometry();
  const render::RayFrame frame = render::ray_frame(view.camera, g, view.width, view.height);
  ui.dragging_3d = ImGui::IsItemActive();
  if (ui.dragging_3d && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    const bool pan = ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle) || io.KeyShift;
    if (!pan) {
      view.camera.azimuth_deg = std::remainder(view.camera.azimuth_deg - 0.5 * io.MouseDelta.x, 360.0);
      view.camera.elevation_deg = std::clamp(view.camera.elevation_deg + 0.5 * io.MouseDelta.y, -89.0, 89.0);
    } else {
      if (ui.session.state().follow_crosshair) ui.session.set_follow_crosshair(false);  // a pan moves the orbit centre
      Vec3 extent = render::volume_extent(g);
      std::array<double, 3> at = view.camera.look_at.value_or(std::array<double, 3>{extent[0] / 2, extent[1] / 2, extent[2] / 2});
      double mm_per_pixel = 2.0 * frame.half_height / view.height;
      if (frame.perspective) {
        Vec3 d{float(at[0] - frame.eye[0]), float(at[1] - frame.eye[1]), float(at[2] - frame.eye[2])};
        mm_per_pixel *= std::sqrt(dot(d, d));
      }
      for (int a = 0; a < 3; ++a)
        at[a] += mm_per_pixel * (-io.MouseDelta.x * frame.right[a] + io.MouseDelta.y * frame.up[a]);
      view.camera.look_at = at;
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0)
    view.camera.zoom = std::clamp(view.camera.zoom * std::pow(1.1, double(io.MouseWheel)), 0.05, 50.0);

  if (ui.show_centrelines && !ui.session.branches().empty()) {
    // The lesions' centrelines (patient mm -> the volume frame), drawn over the image; the
    // selected lesion's stretch in orange.
    const render::RayFrame now = render::ray_frame(view.camera, g, view.width, view.height);
    const auto selected = ui.session.selected_lesion();
    const LesionRow* lesion = selected ? &ui.session.lesions()[*selected] : nullptr;
    for (const auto& [id, points] : ui.session.branches()) {
      double arc = 0;
      ImVec2 prev;
      bool have_prev = false;
      for (size_t k = 0; k < points.size(); ++k) {
        if (k > 0) arc += std::hypot(points[k][0] - points[k - 1][0], points[k][1] - points[k - 1][1], points[k][2] - points[k - 1][2]);
        const auto idx = g.to_index(points[k]);
        Vec3 p;
        for (int a = 0; a < 3; ++a) p[a] = float((idx[a] + 0.5) * g.spacing[a]);
        ImVec2 s;
        if (!project(now, r, p, s)) {
          have_prev = false;
          continue;
        }
        const bool on_lesion = lesion && lesion->branch == id && arc >= lesion->start_arc_mm && arc <= lesion->end_arc_mm;
        if (have_prev) draw->AddLine(prev, s, on_lesion ? IM_COL32(255, 170, 0, 255) : IM_COL32(0, 230, 230, 200), on_lesion ? 3.0f : 1.5f);
        prev = s, have_prev = true;
      }
    }
  }
  if (ui.hover_mpr) {  // the crosshair as a 3D cursor
    auto c = ui.session.crosshair();
    Vec3 centre;
    for (int a = 0; a < 3; ++a) centre[a] = float((c[a] + 0.5) * g.spacing[a]);
    Vec3 extent = render::volume_extent(g);
    const ImU32 colours[3] = {IM_COL32(255, 80, 80, 255), IM_COL32(80, 255, 80, 255), IM_COL32(80, 160, 255, 255)};
    for (int a = 0; a < 3; ++a) {
      Vec3 p0 = centre, p1 = centre;
      p0[a] = 0;
      p1[a] = extent[a];
      ImVec2 s0, s1;
      if (project(frame, r, p0, s0) && project(frame, r, p1, s1)) draw->AddLine(s0, s1, colours[a], 1.5f);
    }
    if (const auto& roi = ui.session.state().roi) {  // and the ROI cube as a wire frame
      auto corner = [&](int i) {
        Vec3 p;
        for (int a = 0; a < 3; ++a) p[a] = float(double((i >> a) & 1 ? (*roi)[a + 3] + 1 : (*roi)[a]) * g.spacing[a]);
        return p;
      };
      for (int i = 0; i < 8; ++i)
        for (int a = 0; a < 3; ++a)
          if (!((i >> a) & 1)) {
            ImVec2 s0, s1;
            if (project(frame, r, corner(i), s0) && project(frame, r, corner(i | (1 << a)), s1))
              draw->AddLine(s0, s1, IM_COL32(255, 204, 0, 255), 1.0f);
          }
    }
  }
  ImGui::End();
}

}  // namespace stenomap::viewer
