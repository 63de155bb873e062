// The parallel-coordinates pane over the feature table (§4.4, Figures 4.5-4.8), drawn by
// the same function as `stenomap explore`'s pcp.png. A left drag along an axis brushes a
// range (a click without a drag clears it); a left drag on an axis label moves the axis;
// a right click on an axis inverts it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "viewer/lesion_reading.h"
#include "viewer/viewer_ui.h"

namespace stenomap::viewer {
namespace {

int nearest_axis(const ViewerUi& ui, float x_local, float tolerance) {
  int best = -1;
  float best_d = tolerance;
  for (size_t a = 0; a < ui.pcp_frame.axis_x.size(); ++a) {
    float d = std::abs(x_local - float(ui.pcp_frame.axis_x[a]));
    if (d <= best_d) best = int(a), best_d = d;
  }
  return best;
}

}  // namespace

ImVec2 pcp_point(const ViewerUi& ui, size_t axis, double value) {
  const Rect& r = ui.layout.pcp;
  double t = texture::pcp_position(ui.pcp_axes.at(axis), value);
  return ImVec2(float(r.x + ui.pcp_frame.axis_x.at(axis)), float(r.y + ui.pcp_frame.y(t)));
}

void draw_pcp(ViewerUi& ui) {
  const Rect& r = ui.layout.pcp;
  ViewerSession& s = ui.session;
  begin_pane("##pcp", r);
  if (!s.features()) {
    if (const auto lesion = s.selected_lesion()) {
      // The selected lesion's reading view (viewer/lesion_reading.h), redrawn when it changes.
      const std::string key = fmt::format("lesion {}|{}x{}|{},{}", *lesion, r.w, r.h, s.state().window, s.state().level);
      if (key != ui.reading_key) {
        ui.reading.upload(render_lesion_reading(s, *lesion, r.w, r.h), true);
        ui.reading_key = key;
      }
      ImGui::GetWindowDrawList()->AddImage(ui.reading.id(), r.min(), ImVec2(float(r.x + ui.reading.width), float(r.y + ui.reading.height)));
      ImGui::End();
      return;
    }
    ImGui::TextDisabled("Parallel coordinates: no feature table.");
    ImGui::TextDisabled("Open one with --features table.sft (`stenomap explore` writes features.sft).");
    if (!s.lesions().empty()) ImGui::TextDisabled("A click on a lesion row shows its CPR and cross-section here.");
    ImGui::End();
    return;
  }
  const texture::FeatureTable& t = *s.features();
  const texture::PcpLayout layout = s.pcp_layout(r.w, r.h);
  auto hl = s.highlight();
  std::string key = fmt::format("{}|{}|{},{},{}|{}x{}", s.pcp_version(), s.selection_version(), hl[0], hl[1], hl[2], r.w, r.h);
  if (key != ui.pcp_key) {
    ui.pcp_axes = texture::pcp_axes(t, layout);
    ui.pcp_frame = texture::pcp_frame(layout, ui.pcp_axes.size());
    if (ui.pcp_axes.size() >= 2) {
      cv::Mat image = texture::draw_parallel_coordinates(t, layout, s.selected_rows(), hl, s.state().brush);
      ui.pcp.upload_bgr(image.data, image.cols, image.rows);
    }
    ui.pcp_key = key;
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (!ui.pcp.empty()) draw->AddImage(ui.pcp.id(), r.min(), ImVec2(float(r.x + ui.pcp.width), float(r.y + ui.pcp.height)));

  ImGui::SetCursorScreenPos(r.min());
  ImGui::InvisibleButton("pcp", ImVec2(float(r.w), float(r.h)), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  ImGuiIO& io = ImGui::GetIO();
  const float lx = io.MousePos.x - r.x, ly = io.MousePos.y - r.y;
  const auto& f = ui.pcp_frame;
  if (ImGui::IsItemActivated()) {
    ui.pcp_drag = ViewerUi::PcpDrag::None;
    ui.pcp_axis = nearest_axis(ui, lx, 12);
    ui.pcp_press_y = ly;
    if (ui.pcp_axis >= 0) {
      const std::string& name = ui.pcp_axes[size_t(ui.pcp_axis)].name;
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
        if (ly >= f.top - 6 && ly <= f.bottom + 6) s.invert_axis(name);
      } else if (ly >= f.top - 6 && ly <= f.bottom + 6) {
        ui.pcp_drag = ViewerUi::PcpDrag::Brush;
      } else if (ly > f.bottom + 8) {
        ui.pcp_drag = ViewerUi::PcpDrag::Move;
      }
    }
  }
  if (ImGui::IsItemActive() && ui.pcp_drag == ViewerUi::PcpDrag::Brush && std::abs(ly - ui.pcp_press_y) >= 3 &&
      (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    const texture::PcpAxis& axis = ui.pcp_axes[size_t(ui.pcp_axis)];
    s.brush(axis.name, texture::pcp_value(axis, f.t(ui.pcp_press_y)), texture::pcp_value(axis, f.t(ly)));
  }
  if (ImGui::IsItemActive() && ui.pcp_drag == ViewerUi::PcpDrag::Move) {
    draw->AddLine(ImVec2(io.MousePos.x, float(r.y) + float(f.top)), ImVec2(io.MousePos.x, float(r.y) + float(f.bottom)),
                  IM_COL32(200, 0, 0, 255), 2);
  }
  if (ImGui::IsItemDeactivated()) {
    if (ui.pcp_drag == ViewerUi::PcpDrag::Brush && std::abs(ly - ui.pcp_press_y) < 3)
      s.clear_brush(ui.pcp_axes[size_t(ui.pcp_axis)].name);
    if (ui.pcp_drag == ViewerUi::PcpDrag::Move) {
      int target = nearest_axis(ui, lx, float(r.w));
      if (target >= 0) s.move_axis(size_t(ui.pcp_axis), size_t(target));
    }
    ui.pcp_drag = ViewerUi::PcpDrag::None;
  }
  ImGui::End();
}

}  // namespace stenomap::viewer
