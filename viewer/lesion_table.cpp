// The lesion table (in the controls pane): one row per lesion of lesions.json, its
// degree, length, minimal lumen diameter, plaque and branch; a click on a row selects it
// (ViewerSession::select_lesion: the crosshair on the lesion, the 3D camera facing it).
#include <fmt/format.h>

#include "viewer/viewer_ui.h"

namespace stenomap::viewer {

void draw_lesion_table(ViewerUi& ui) {
  const auto& rows = ui.session.lesions();
  ui.lesion_rows.assign(rows.size(), ImVec2(-1, -1));
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("##lesions", 6, flags)) return;
  for (const char* h : {"#", "degree", "length", "MLD", "plaque", "branch"}) ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  const auto selected = ui.session.selected_lesion();
  for (size_t i = 0; i < rows.size(); ++i) {
    const LesionRow& l = rows[i];
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    const std::string label = fmt::format("{}{}##lesion{}", l.id, l.significant ? " *" : "", i);
    if (ImGui::Selectable(label.c_str(), selected && *selected == i, ImGuiSelectableFlags_SpanAllColumns)) {
      try {
        ui.session.select_lesion(i);
        ui.report(fmt::format("lesion {}: {:.0f} % over {:.1f} mm, branch {}", l.id, l.degree_percent, l.length_mm, l.branch), false);
      } catch (const std::exception& e) {
        ui.report(e.what(), true);
      }
    }
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    ui.lesion_rows[i] = ImVec2(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y));
    ImGui::TableSetColumnIndex(1);
    ImGui::Text("%.0f %%", l.degree_percent);
    ImGui::TableSetColumnIndex(2);
    ImGui::Text("%.1f mm", l.length_mm);
    ImGui::TableSetColumnIndex(3);
    ImGui::Text("%.2f mm", l.mld_mm);
    ImGui::TableSetColumnIndex(4);
    ImGui::TextUnformatted(l.plaque.c_str());
    ImGui::TableSetColumnIndex(5);
    ImGui::Text("%d", l.branch);
  }
  ImGui::EndTable();
  ImGui::TextDisabled("* significant; a click faces the lesion");
  if (!ui.session.branches().empty()) ImGui::Checkbox("centrelines in 3D", &ui.show_centrelines);
}

}  // namespace stenomap::viewer
