// The 1-D TF editor over the intensity histogram: opacity control points on the upper
// canvas, colour control points on the strip under it. Drag a point to move it, double-
// click to add one, right-click to delete one; the selected colour point is edited with
// the colour picker. Presets load and save as ParaView JSON, like `stenomap render --tf`.
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "framework/render/paraview_preset.h"
#include "viewer/viewer_ui.h"

namespace stenomap::viewer {
namespace {

constexpr int kBins = 128;

// The histogram range: the TF's control points and the 0.5 to 99.5 % of the intensities.
void prepare(ViewerUi& ui) {
  if (!ui.histogram.empty()) return;
  const Volume<float>& v = ui.session.intensity();
  const std::vector<float> sample = sorted_sample(v);
  double lo = sample[size_t(0.005 * (sample.size() - 1))], hi = sample[size_t(0.995 * (sample.size() - 1))];
  auto tf = ui.session.state().panel.tf.range();
  lo = std::min(lo, tf[0]);
  hi = std::max(hi, tf[1]);
  if (!(hi > lo)) hi = lo + 1;
  ui.tf_range = {lo, hi};
  std::vector<double> counts(kBins, 0);
  for (float x : sample) {
    int b = int((x - lo) / (hi - lo) * kBins);
    if (b >= 0 && b < kBins) counts[size_t(b)] += 1;
  }
  double top = std::log1p(*std::max_element(counts.begin(), counts.end()));
  for (double c : counts) ui.histogram.push_back(top > 0 ? float(std::log1p(c) / top) : 0.f);
}

}  // namespace

void draw_tf_editor(ViewerUi& ui, float width) {
  prepare(ui);
  ViewerSession& s = ui.session;
  render::TransferFunction1D tf = s.state().panel.tf;
  bool changed = false;
  const double lo = ui.tf_range[0], hi = ui.tf_range[1];
  const float h = 110, strip = 14;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ui.tf_canvas_min = p0;
  ui.tf_canvas_size = ImVec2(width, h);
  if (ui.tf_point >= int(tf.opacity.size())) ui.tf_point = -1;  // the TF was replaced
  if (ui.tf_color >= int(tf.colors.size())) ui.tf_color = -1;
  if (ui.tf_color_drag >= int(tf.colors.size())) ui.tf_color_drag = -1;
  auto x_of = [&](double v) { return p0.x + float((v - lo) / (hi - lo) * width); };
  auto value_of = [&](float x) { return lo + double((x - p0.x) / width) * (hi - lo); };
  auto y_of = [&](float a) { return p0.y + (1 - a) * h; };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + h), IM_COL32(25, 25, 30, 255));
  for (int b = 0; b < kBins; ++b) {
    float x0 = p0.x + width * b / kBins, x1 = p0.x + width * (b + 1) / kBins;
    draw->AddRectFilled(ImVec2(x0, p0.y + h * (1 - ui.histogram[size_t(b)])), ImVec2(x1, p0.y + h), IM_COL32(80, 80, 90, 255));
  }
  for (size_t i = 0; i + 1 < tf.opacity.size(); ++i)
    draw->AddLine(ImVec2(x_of(tf.opacity[i].x), y_of(tf.opacity[i].alpha)),
                  ImVec2(x_of(tf.opacity[i + 1].x), y_of(tf.opacity[i + 1].alpha)), IM_COL32(255, 255, 255, 255), 1.5f);
  for (size_t i = 0; i < tf.opacity.size(); ++i) {
    render::Rgba c = tf.evaluate(tf.opacity[i].x);
    ImVec2 q(x_of(tf.opacity[i].x), y_of(tf.opacity[i].alpha));
    draw->AddCircleFilled(q, 4, ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, 1)));
    draw->AddCircle(q, 4, int(i) == ui.tf_point ? IM_COL32(255, 255, 0, 255) : IM_COL32(255, 255, 255, 255));
  }
  ImGui::InvisibleButton("tf_opacity", ImVec2(width, h), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  ImGuiIO& io = ImGui::GetIO();
  auto nearest = [&](const auto& points, auto y_of_point) {
    int best = -1;
    float best_d = 7;
    for (size_t i = 0; i < points.size(); ++i) {
      float dx = io.MousePos.x - x_of(points[i].x), dy = io.MousePos.y - y_of_point(points[i]);
      if (std::hypot(dx, dy) < best_d) best = int(i), best_d = std::hypot(dx, dy);
    }
    return best;
  };
  auto opacity_y = [&](const render::OpacityPoint& p) { return y_of(p.alpha); };
  if (ImGui::IsItemActivated()) ui.tf_point = nearest(tf.opacity, opacity_y);
  if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && ui.tf_point < 0) {
    render::OpacityPoint p{value_of(io.MousePos.x), std::clamp(1 - (io.MousePos.y - p0.y) / h, 0.f, 1.f)};
    tf.opacity.insert(std::upper_bound(tf.opacity.begin(), tf.opacity.end(), p, [](auto& a, auto& b) { return a.x < b.x; }), p);
    changed = true;
  } else if (ImGui::IsItemClicked(ImGuiMouseButton_Right) && ui.tf_point >= 0 && tf.opacity.size() > 1) {
    tf.opacity.erase(tf.opacity.begin() + ui.tf_point);
    ui.tf_point = -1;
    changed = true;
  } else if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left) && ui.tf_point >= 0 &&
             (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    auto& p = tf.opacity[size_t(ui.tf_point)];
    double left = ui.tf_point > 0 ? tf.opacity[size_t(ui.tf_point) - 1].x : -1e30;
    double right = size_t(ui.tf_point) + 1 < tf.opacity.size() ? tf.opacity[size_t(ui.tf_point) + 1].x : 1e30;
    p.x = std::clamp(value_of(io.MousePos.x), left, right);
    p.alpha = std::clamp(1 - (io.MousePos.y - p0.y) / h, 0.f, 1.f);
    changed = true;
  }

  // the colour strip
  const ImVec2 s0(p0.x, p0.y + h + 3);
  for (int i = 0; i < int(width); ++i) {
    render::Rgba c = tf.evaluate(value_of(p0.x + i + 0.5f));
    draw->AddRectFilled(ImVec2(s0.x + i, s0.y), ImVec2(s0.x + i + 1, s0.y + strip), ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, 1)));
  }
  for (size_t i = 0; i < tf.colors.size(); ++i) {
    float x = x_of(tf.colors[i].x);
    draw->AddTriangleFilled(ImVec2(x, s0.y + strip), ImVec2(x - 5, s0.y + strip + 8), ImVec2(x + 5, s0.y + strip + 8),
                            int(i) == ui.tf_color ? IM_COL32(255, 255, 0, 255) : IM_COL32(220, 220, 220, 255));
  }
  ImGui::SetCursorScreenPos(ImVec2(s0.x, s0.y - 1));
  ImGui::InvisibleButton("tf_colors", ImVec2(width, strip + 10), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  auto colour_y = [&](const render::ColorPoint&) { return s0.y + strip + 4; };
  if (ImGui::IsItemActivated()) {
    ui.tf_color_drag = nearest(tf.colors, colour_y);
    if (ui.tf_color_drag >= 0) ui.tf_color = ui.tf_color_drag;
    ui.tf_point = -1;
  }
  if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
    double x = value_of(io.MousePos.x);
    render::Rgba c = tf.evaluate(x);
    render::ColorPoint p{x, c.r, c.g, c.b};
    auto it = tf.colors.insert(std::upper_bound(tf.colors.begin(), tf.colors.end(), p, [](auto& a, auto& b) { return a.x < b.x; }), p);
    ui.tf_color = int(it - tf.colors.begin());
    changed = true;
  } else if (ImGui::IsItemClicked(ImGuiMouseButton_Right) && ui.tf_color_drag >= 0 && tf.colors.size() > 1) {
    tf.colors.erase(tf.colors.begin() + ui.tf_color_drag);
    ui.tf_color = ui.tf_color_drag = -1;
    changed = true;
  } else if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left) && ui.tf_color_drag >= 0 && io.MouseDelta.x != 0) {
    const int i = ui.tf_color_drag;
    auto& p = tf.colors[size_t(i)];
    double left = i > 0 ? tf.colors[size_t(i) - 1].x : -1e30;
    double right = size_t(i) + 1 < tf.colors.size() ? tf.colors[size_t(i) + 1].x : 1e30;
    p.x = std::clamp(value_of(io.MousePos.x), left, right);
    changed = true;
  }
  ImGui::Text("%.0f", lo);
  ImGui::SameLine(width - 40);
  ImGui::Text("%.0f", hi);
  if (ui.tf_color >= 0 && size_t(ui.tf_color) < tf.colors.size()) {
    auto& p = tf.colors[size_t(ui.tf_color)];
    float c[3] = {p.r, p.g, p.b};
    if (ImGui::ColorEdit3(fmt::format("colour at {:.0f}", p.x).c_str(), c)) {
      p.r = c[0], p.g = c[1], p.b = c[2];
      changed = true;
    }
  }
  if (changed) s.set_tf(tf);

  ImGui::InputText("##preset", &ui.preset_path);
  ImGui::SameLine();
  if (ImGui::Button("load")) {
    try {
      s.set_tf(render::read_paraview_preset(ui.preset_path));
      ui.histogram.clear();
      ui.tf_point = ui.tf_color = ui.tf_color_drag = -1;
      ui.report("loaded " + ui.preset_path, false);
    } catch (const std::exception& e) {
      ui.report(e.what(), true);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("save")) {
    try {
      render::write_paraview_preset(s.state().panel.tf, ui.preset_path);
      ui.report("saved " + ui.preset_path, false);
    } catch (const std::exception& e) {
      ui.report(e.what(), true);
    }
  }
}

}  // namespace stenomap::viewer
