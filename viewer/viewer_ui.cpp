#include "viewer/viewer_ui.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <cmath>

namespace stenomap::viewer {

namespace {
constexpr int kGap = 6, kControlsWidth = 340, kMprWidth = 220, kPcpHeight = 250;
}

Layout make_layout(int w, int h) {
  Layout l;
  l.controls = {kGap, kGap, kControlsWidth, h + kGap + kPcpHeight};
  l.view3d = {2 * kGap + kControlsWidth, kGap, w, h};
  const int mpr_h = std::max(60, (h - 2 * kGap) / 3);
  for (int i = 0; i < 3; ++i) l.mpr[i] = {l.view3d.x + w + kGap, kGap + i * (mpr_h + kGap), kMprWidth, mpr_h};
  l.pcp = {l.view3d.x, kGap + std::max(h, 3 * mpr_h + 2 * kGap) + kGap, w + kGap + kMprWidth, kPcpHeight};
  l.width = l.mpr[0].x + kMprWidth + kGap;
  l.height = l.pcp.y + kPcpHeight + kGap;
  l.controls.h = l.height - 2 * kGap;
  return l;
}

std::array<int, 2> view_size_for_window(int width, int height) {
  // The fixed parts around a pane tall enough for the slice panes' minimum height.
  const int n = 600;
  const Layout unit = make_layout(n, n);
  return {std::max(64, width - (unit.width - n)), std::max(64, height - (unit.height - n))};
}

Texture::~Texture() {
  if (name_) glDeleteTextures(1, &name_);
}

void Texture::ensure(int w, int h, bool smooth) {
  if (!name_) glGenTextures(1, &name_);
  glBindTexture(GL_TEXTURE_2D, name_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, smooth ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, smooth ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  width = w;
  height = h;
}

void Texture::upload(const render::Image& image, bool smooth) {
  ensure(image.width, image.height, smooth);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
}

void Texture::upload_bgr(const uint8_t* data, int w, int h) {
  ensure(w, h, false);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, w, h, 0, GL_BGR, GL_UNSIGNED_BYTE, data);
}

// Image pixel p along an axis covers voxel floor((p + 0.5) * pixel_mm / spacing); as a
// continuous mapping, voxel coordinate c (centres at i + 0.5) sits at p = c * spacing / pixel_mm.
ImVec2 MprPane::window_of(const Geometry& g, double column, double row) const {
  double px = (column + 0.5) * g.spacing[axes.column_axis] / pixel_mm;
  double py = (row + 0.5) * g.spacing[axes.row_axis] / pixel_mm;
  if (axes.rows_up) py = image_h - py;
  return ImVec2(origin.x + float(px) * scale, origin.y + float(py) * scale);
}

std::array<int64_t, 2> MprPane::voxel_at(const Geometry& g, ImVec2 p) const {
  double px = (p.x - origin.x) / scale, py = (p.y - origin.y) / scale;
  if (axes.rows_up) py = image_h - py;
  auto voxel = [&](double pixels, int axis) {
    return std::clamp<int64_t>(int64_t(std::floor(pixels * pixel_mm / g.spacing[axis])), 0, g.size[axis] - 1);
  };
  return {voxel(px, axes.column_axis), voxel(py, axes.row_axis)};
}

float MprPane::column_edge(const Geometry& g, double i) const {
  return origin.x + float(i * g.spacing[axes.column_axis] / pixel_mm) * scale;
}

float MprPane::row_edge(const Geometry& g, double i) const {
  double py = i * g.spacing[axes.row_axis] / pixel_mm;
  if (axes.rows_up) py = image_h - py;
  return origin.y + float(py) * scale;
}

void ViewerUi::report(const std::string& message, bool error) {
  status = message;
  status_is_error = error;
}

std::string view_key(uint64_t scene_version, const render::ViewSettings& v) {
  const auto& c = v.camera;
  std::string at = c.look_at ? fmt::format("{},{},{}", (*c.look_at)[0], (*c.look_at)[1], (*c.look_at)[2]) : "centre";
  return fmt::format("{}|{}x{}|{},{},{},{},{},{}|{}|{},{},{},{},{},{}|{},{},{}|{},{},{},{},{}|{},{}", scene_version, v.width,
                     v.height, c.azimuth_deg, c.elevation_deg, c.zoom, c.perspective, c.fov_deg, at, v.step_voxels,
                     v.clip.lo[0], v.clip.lo[1], v.clip.lo[2], v.clip.hi[0], v.clip.hi[1], v.clip.hi[2], v.background.r,
                     v.background.g, v.background.b, v.shading.enabled, v.shading.ambient, v.shading.diffuse,
                     v.shading.specular, v.shading.shininess, v.termination, 0);
}

std::string ViewerUi::full_key() const { return view_key(session.scene_version(), session.view()); }

void begin_pane(const char* name, const Rect& r, bool scroll) {
  ImGui::SetNextWindowPos(r.min());
  ImGui::SetNextWindowSize(ImVec2(float(r.w), float(r.h)));
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (scroll) flags &= ~ImGuiWindowFlags_NoScrollbar;
  else flags |= ImGuiWindowFlags_NoScrollWithMouse;
  // Image panes have no padding: ImGui clips a window's content to half its padding
  // inside the border, which would cut the images' edges.
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, scroll ? ImGui::GetStyle().WindowPadding : ImVec2(0, 0));
  ImGui::Begin(name, nullptr, flags);
  ImGui::PopStyleVar();
}

}  // namespace stenomap::viewer
