// The controls: the strategy and its declared parameters (widgets made from the plugin's
// parameter declaration, as `stenomap list` shows it), rendering settings, slices, the
// selection (k-means), the TF editor, and saving the state.
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

#include "viewer/viewer_ui.h"

namespace stenomap::viewer {
namespace {

// One widget per declared parameter; a change is sent back as text through the declaration.
void parameter_widget(ViewerUi& ui, const ParamSpec& spec, const ParamSet& values) {
  ViewerSession& s = ui.session;
  const char* name = spec.name.c_str();
  std::optional<std::string> text;
  switch (spec.type) {
    case ParamType::Float: {
      float v = float(values.get_float(spec.name));
      bool changed = spec.min && spec.max ? ImGui::SliderFloat(name, &v, float(*spec.min), float(*spec.max), "%.3f")
                                          : ImGui::DragFloat(name, &v, 0.01f);
      if (changed) text = fmt::format("{}", v);
      break;
    }
    case ParamType::Int: {
      int v = int(values.get_int(spec.name));
      bool changed = spec.min && spec.max ? ImGui::SliderInt(name, &v, int(*spec.min), int(*spec.max)) : ImGui::InputInt(name, &v);
      if (changed) text = std::to_string(v);
      break;
    }
    case ParamType::Bool: {
      bool v = values.get_bool(spec.name);
      if (ImGui::Checkbox(name, &v)) text = v ? "true" : "false";
      break;
    }
    case ParamType::Choice: {
      const std::string& current = values.get_string(spec.name);
      if (ImGui::BeginCombo(name, current.c_str())) {
        for (const auto& c : spec.choices)
          if (ImGui::Selectable(c.c_str(), c == current)) text = c;
        ImGui::EndCombo();
      }
      break;
    }
    case ParamType::FloatList: {
      const auto& v = values.get_floats(spec.name);
      if (v.size() == 3 && spec.min == 0.0 && spec.max == 1.0) {
        float c[3] = {float(v[0]), float(v[1]), float(v[2])};
        if (ImGui::ColorEdit3(name, c)) text = fmt::format("{},{},{}", c[0], c[1], c[2]);
      } else {
        ImGui::Text("%s = %s", name, format_param(v).c_str());
      }
      break;
    }
    case ParamType::String: {
      std::string v = values.get_string(spec.name);
      if (ImGui::InputText(name, &v, ImGuiInputTextFlags_EnterReturnsTrue)) text = v;
      break;
    }
  }
  if (ImGui::IsItemHovered() && !spec.doc.empty()) ImGui::SetTooltip("%s", spec.doc.c_str());
  if (text) {
    try {
      s.set_parameter(spec.name, *text);
    } catch (const std::exception& e) {
      ui.report(e.what(), true);
    }
  }
}

void strategy_section(ViewerUi& ui) {
  ViewerSession& s = ui.session;
  const std::string current = s.state().panel.strategy;
  if (ImGui::BeginCombo("strategy", current.c_str())) {
    for (const auto& name : s.strategies())
      if (ImGui::Selectable(name.c_str(), name == current)) {
        try {
          s.set_strategy(name);
          ui.report("strategy " + name, false);
        } catch (const std::exception& e) {
          ui.report(e.what(), true);
        }
      }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", s.strategy_info().doc.c_str());
  const ParamSet values = s.parameters();
  ImGui::PushID("parameters");  // a parameter named like a fixed control keeps its own id
  for (const auto& spec : s.strategy_info().params) parameter_widget(ui, spec, values);
  ImGui::PopID();
}

void rendering_section(ViewerUi& ui) {
  render::ViewSettings& v = ui.session.view();
  ImGui::SliderFloat("step (voxels)", &v.step_voxels, 0.1f, 2.0f, "%.2f");
  ImGui::Checkbox("shading", &v.shading.enabled);
  ImGui::SameLine();
  ImGui::Checkbox("perspective", &v.camera.perspective);
  float zoom = float(v.camera.zoom);
  if (ImGui::SliderFloat("zoom", &zoom, 0.1f, 10.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) v.camera.zoom = zoom;
  float bg[3] = {v.background.r, v.background.g, v.background.b};
  if (ImGui::ColorEdit3("background", bg)) v.background = {bg[0], bg[1], bg[2]};
  if (ImGui::Button("reset camera")) {
    ui.session.set_follow_crosshair(false);  // the orbit centre is the volume's again
    v.camera.azimuth_deg = v.camera.elevation_deg = 0;
    v.camera.zoom = 1;
    v.camera.look_at.reset();
  }
  ImGui::SameLine();
  ImGui::TextDisabled("az %.0f el %.0f", v.camera.azimuth_deg, v.camera.elevation_deg);
}

void slices_section(ViewerUi& ui) {
  ViewerSession& s = ui.session;
  float w = float(s.state().window), l = float(s.state().level);
  bool changed = ImGui::DragFloat("window (HU)", &w, 5, 1, 5000, "%.0f");
  changed |= ImGui::DragFloat("level (HU)", &l, 5, -2000, 4000, "%.0f");
  if (changed) s.set_window_level(w, l);
  auto c = s.crosshair();
  ImGui::Text("crosshair %lld, %lld, %lld", (long long)c[0], (long long)c[1], (long long)c[2]);
  bool follow = s.state().follow_crosshair, clip = s.state().clip_to_roi;
  if (ImGui::Checkbox("orbit crosshair", &follow)) s.set_follow_crosshair(follow);
  ImGui::SameLine();
  if (ImGui::Checkbox("clip to ROI", &clip)) s.set_clip_to_roi(clip);
  if (const auto& roi = s.state().roi) {
    ImGui::Text("ROI %lld..%lld, %lld..%lld, %lld..%lld", (long long)(*roi)[0], (long long)(*roi)[3], (long long)(*roi)[1],
                (long long)(*roi)[4], (long long)(*roi)[2], (long long)(*roi)[5]);
    ImGui::SameLine();
    if (ImGui::SmallButton("clear ROI")) s.clear_roi();
  } else {
    ImGui::TextDisabled("ROI: right-drag in a slice");
  }
}

void selection_section(ViewerUi& ui) {
  ViewerSession& s = ui.session;
  ImGui::Text("selection: %s, %zu voxels", to_string(s.state().selection), s.selected_voxels());
  if (!s.features()) {
    ImGui::TextDisabled("brushing and k-means need --features");
    return;
  }
  int& k = ui.kmeans_k;
  if (k == 0) k = s.state().k;
  ImGui::SliderInt("k", &k, 2, 10);
  ImGui::SameLine();
  if (ImGui::Button("k-means")) {
    try {
      s.run_kmeans(k);
    } catch (const std::exception& e) {
      ui.report(e.what(), true);
    }
  }
  if (const auto& c = s.clusters()) {
    std::string label = fmt::format("cluster {} ({} voxels)", s.state().cluster, c->sizes[size_t(s.state().cluster)]);
    if (ImGui::BeginCombo("cluster", label.c_str())) {
      for (size_t i = 0; i < c->sizes.size(); ++i)
        if (ImGui::Selectable(fmt::format("cluster {} ({} voxels)", i, c->sizes[i]).c_str(), int(i) == s.state().cluster))
          s.select_cluster(int(i));
      ImGui::EndCombo();
    }
  }
  if (ImGui::Button("clear selection")) s.clear_selection();
}

}  // namespace

void draw_controls(ViewerUi& ui) {
  begin_pane("##controls", ui.layout.controls, true);
  ImGui::PushItemWidth(170);
  ImGui::TextUnformatted("stenomap view");
  ImGui::TextDisabled("%s", ui.worker.describe().c_str());
  const bool full = ui.shown_key == ui.full_key();
  ImGui::Text("%s, %.0f ms a frame", full ? "full resolution" : "preview", 1000 * ui.last_frame_seconds);
  if (!ui.status.empty()) {
    if (ui.status_is_error) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", ui.status.c_str());
    else ImGui::TextWrapped("%s", ui.status.c_str());
  }
  if (!ui.session.lesions().empty() && ImGui::CollapsingHeader("Lesions", ImGuiTreeNodeFlags_DefaultOpen))
    draw_lesion_table(ui);
  if (ImGui::CollapsingHeader("Classification", ImGuiTreeNodeFlags_DefaultOpen)) strategy_section(ui);
  if (ImGui::CollapsingHeader("Transfer function", ImGuiTreeNodeFlags_DefaultOpen)) draw_tf_editor(ui, 320);
  if (ImGui::CollapsingHeader("Rendering")) rendering_section(ui);
  if (ImGui::CollapsingHeader("Slices", ImGuiTreeNodeFlags_DefaultOpen)) slices_section(ui);
  if (ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) selection_section(ui);
  if (ImGui::CollapsingHeader("State", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputText("##state", &ui.state_path);
    ImGui::SameLine();
    if (ImGui::Button("save state")) {
      try {
        ui.session.save(ui.state_path);
        ui.report("saved " + ui.state_path, false);
      } catch (const std::exception& e) {
        ui.report(e.what(), true);
      }
    }
    // The 3D pane as shown, beside the state: <stem>.png (`stenomap figure` makes the same image).
    const bool final_image = ui.shown_key == ui.full_key() && !ui.last_full.rgb.empty();
    if (!final_image) ImGui::BeginDisabled();
    if (ImGui::Button("save image")) {
      std::filesystem::path png = std::filesystem::path(ui.state_path).replace_extension(".png");
      try {
        render::write_png(ui.last_full, png.string());
        ui.report("saved " + png.string(), false);
      } catch (const std::exception& e) {
        ui.report(e.what(), true);
      }
    }
    if (!final_image) ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("the 3D view, beside the state");
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace stenomap::viewer
