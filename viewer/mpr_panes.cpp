// The slice panes (axial, coronal, sagittal through the crosshair): the grey values by
// window/level, the stenosis map in green (as in Figure 3.5c), the selected voxels in
// the highlight colour, the crosshair and the ROI cube. Left click or drag moves the
// crosshair; a left drag on an edge of the ROI cube moves that edge; a right drag draws
// a new cube face in this plane (the depth is kept, or made as deep as the face is wide);
// the wheel steps through slices.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "viewer/viewer_ui.h"

namespace stenomap::viewer {
namespace {

const char* kNames[3] = {"axial", "coronal", "sagittal"};

void refresh(ViewerUi& ui, MprPane& pane, const Rect& r) {
  ViewerSession& s = ui.session;
  const Geometry& g = s.intensity().geometry();
  pane.axes = render::mpr_plane_axes(pane.plane);
  const auto at = s.crosshair();
  auto hl = s.highlight();
  std::string key = fmt::format("{}|{}|{}|{}|{},{},{}|{}x{}", at[pane.axes.normal_axis], s.state().window, s.state().level,
                                s.selection_version(), hl[0], hl[1], hl[2], r.w, r.h);
  if (key == pane.key) return;
  render::MprOptions o;
  o.at = at;
  o.window = s.state().window;
  o.level = s.state().level;
  o.map = s.map();
  o.map_style = render::MprOptions::MapStyle::Degree;
  if (s.selected_voxels() > 0) o.selection = s.selection();
  o.selection_color = {hl[0], hl[1], hl[2]};
  pane.pixel_mm = std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
  render::Image image = render::render_mpr_plane(s.intensity(), o, pane.plane);
  pane.image_w = image.width;
  pane.image_h = image.height;
  pane.texture.upload(image, false);
  pane.scale = std::min(float(r.w) / image.width, float(r.h) / image.height);
  pane.origin = ImVec2(r.x + 0.5f * (r.w - pane.scale * image.width), r.y + 0.5f * (r.h - pane.scale * image.height));
  pane.key = key;
}

void draw_pane(ViewerUi& ui, int index) {
  ViewerSession& s = ui.session;
  MprPane& pane = ui.mpr[index];
  pane.plane = render::MprPlane(index);
  const Rect& r = ui.layout.mpr[index];
  const Geometry& g = s.intensity().geometry();
  begin_pane(fmt::format("##mpr{}", index).c_str(), r);
  refresh(ui, pane, r);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 i0 = pane.origin, i1(pane.origin.x + pane.scale * pane.image_w, pane.origin.y + pane.scale * pane.image_h);
  draw->AddImage(pane.texture.id(), i0, i1);
  const int col = pane.axes.column_axis, row = pane.axes.row_axis, normal = pane.axes.normal_axis;
  auto at = s.crosshair();
  ImVec2 c = pane.window_of(g, double(at[col]), double(at[row]));
  draw->AddLine(ImVec2(c.x, i0.y), ImVec2(c.x, i1.y), IM_COL32(255, 255, 0, 140));
  draw->AddLine(ImVec2(i0.x, c.y), ImVec2(i1.x, c.y), IM_COL32(255, 255, 0, 140));
  const auto& roi = s.state().roi;
  if (roi && at[normal] >= (*roi)[normal] && at[normal] <= (*roi)[normal + 3]) {
    float x0 = pane.column_edge(g, double((*roi)[col])), x1 = pane.column_edge(g, double((*roi)[col + 3] + 1));
    float y0 = pane.row_edge(g, double((*roi)[row])), y1 = pane.row_edge(g, double((*roi)[row + 3] + 1));
    draw->AddRect(ImVec2(std::min(x0, x1), std::min(y0, y1)), ImVec2(std::max(x0, x1), std::max(y0, y1)),
                  IM_COL32(255, 204, 0, 255), 0, 0, 1.5f);
  }
  draw->AddText(ImVec2(float(r.x + 4), float(r.y + 2)), IM_COL32(255, 255, 255, 220),
                fmt::format("{} {}={}", kNames[index], "xyz"[normal], at[normal]).c_str());

  ImGui::SetCursorScreenPos(r.min());
  ImGui::InvisibleButton("slice", ImVec2(float(r.w), float(r.h)), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ui.hover_mpr = true;
  const auto voxel = pane.voxel_at(g, io.MousePos);
  if (ImGui::IsItemActivated()) {
    ui.roi_pane = index;
    ui.roi_edge = -1;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
      ui.roi_anchor = voxel;
      ui.roi_edge = 4;  // a new face
      ui.roi_depth.reset();
      if (roi) ui.roi_depth = std::array<int64_t, 2>{(*roi)[normal], (*roi)[normal + 3]};
    } else if (roi) {
      float x0 = pane.column_edge(g, double((*roi)[col])), x1 = pane.column_edge(g, double((*roi)[col + 3] + 1));
      float y0 = pane.row_edge(g, double((*roi)[row])), y1 = pane.row_edge(g, double((*roi)[row + 3] + 1));
      const float m = io.MousePos.x, n = io.MousePos.y, near = 5;
      const bool in_x = m > std::min(x0, x1) - near && m < std::max(x0, x1) + near;
      const bool in_y = n > std::min(y0, y1) - near && n < std::max(y0, y1) + near;
      if (in_y && std::abs(m - x0) < near) ui.roi_edge = 0;
      else if (in_y && std::abs(m - x1) < near) ui.roi_edge = 1;
      else if (in_x && std::abs(n - y0) < near) ui.roi_edge = 2;
      else if (in_x && std::abs(n - y1) < near) ui.roi_edge = 3;
    }
  }
  if (ImGui::IsItemActive() && ui.roi_pane == index) {
    if (ui.roi_edge == 4) {
      std::array<int64_t, 6> box;
      box[col] = ui.roi_anchor[0], box[col + 3] = voxel[0];
      box[row] = ui.roi_anchor[1], box[row + 3] = voxel[1];
      if (ui.roi_depth) {
        box[normal] = (*ui.roi_depth)[0], box[normal + 3] = (*ui.roi_depth)[1];
      } else {  // a new cube: as deep as the face is wide, centred on the slice
        int64_t half = std::max(std::abs(voxel[0] - ui.roi_anchor[0]), std::abs(voxel[1] - ui.roi_anchor[1])) / 2;
        box[normal] = at[normal] - half, box[normal + 3] = at[normal] + half;
      }
      if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || ImGui::IsItemActivated()) s.set_roi(box);
    } else if (ui.roi_edge >= 0 && roi) {
      std::array<int64_t, 6> box = *roi;
      // an edge stops at the opposite one, so the cube never turns inside out
      if (ui.roi_edge == 0) box[col] = std::min(voxel[0], box[col + 3]);
      if (ui.roi_edge == 1) box[col + 3] = std::max(voxel[0], box[col]);
      if (ui.roi_edge == 2) box[row] = std::min(voxel[1], box[row + 3]);
      if (ui.roi_edge == 3) box[row + 3] = std::max(voxel[1], box[row]);
      if (box != *roi) s.set_roi(box);
    } else if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      auto next = at;
      next[col] = voxel[0];
      next[row] = voxel[1];
      if (next != at) s.set_crosshair(next);
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
    auto next = at;
    next[normal] += int64_t(io.MouseWheel > 0 ? 1 : -1);
    s.set_crosshair(next);
  }
  ImGui::End();
}

}  // namespace

void draw_mpr_panes(ViewerUi& ui) {
  ui.hover_mpr = false;
  for (int i = 0; i < 3; ++i) draw_pane(ui, i);
}

}  // namespace stenomap::viewer
