#pragma once
// The window's panes and what they share (internal to viewer/). Every pane is a fixed
// rectangle of the window; interaction goes through Dear ImGui's input state, so the
// script player (viewer_app.cpp) drives the same handlers as a real mouse.
#include <imgui.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "framework/render/mpr.h"
#include "methods/texture/parallel_coordinates.h"
#include "viewer/render_worker.h"
#include "viewer/viewer_session.h"

namespace stenomap::viewer {

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
  ImVec2 min() const { return ImVec2(float(x), float(y)); }
  ImVec2 max() const { return ImVec2(float(x + w), float(y + h)); }
  ImVec2 at(double fx, double fy) const { return ImVec2(float(x + fx * w), float(y + fy * h)); }
};

// controls | 3D view | axial, coronal, sagittal stacked
//          | parallel coordinates (under the 3D view and the slices)
struct Layout {
  int width = 0, height = 0;
  Rect controls, view3d, mpr[3], pcp;
};
Layout make_layout(int view_width, int view_height);
// The 3D pane's size for which make_layout fills a window of this size (at least 64 x 64).
std::array<int, 2> view_size_for_window(int window_width, int window_height);

// An RGB texture of the window's context, replaced in place.
class Texture {
 public:
  Texture() = default;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  ~Texture();
  void upload(const render::Image& image, bool smooth);
  void upload_bgr(const uint8_t* data, int width, int height);
  ImTextureID id() const { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(name_)); }
  bool empty() const { return name_ == 0; }
  int width = 0, height = 0;

 private:
  void ensure(int w, int h, bool smooth);
  unsigned name_ = 0;
};

// One MPR pane: the slice image fitted into its rectangle.
struct MprPane {
  render::MprPlane plane = render::MprPlane::Axial;
  render::MprPlaneAxes axes{0, 1, 2, false};
  double pixel_mm = 1;
  int image_w = 0, image_h = 0;
  float scale = 1;
  ImVec2 origin;  // window position of the image's top-left corner
  Texture texture;
  std::string key;
  // Window position of the centre of voxel index `column`, `row` (and back).
  ImVec2 window_of(const Geometry& g, double column, double row) const;
  std::array<int64_t, 2> voxel_at(const Geometry& g, ImVec2 p) const;
  // Window coordinate of a voxel boundary (index i's low edge) along the column / row axis.
  float column_edge(const Geometry& g, double i) const;
  float row_edge(const Geometry& g, double i) const;
};

struct ViewerUi {
  ViewerUi(ViewerSession& s, RenderWorker& w, const Layout& l) : session(s), worker(w), layout(l) {}
  ViewerSession& session;
  RenderWorker& worker;
  Layout layout;
  int preview_scale = 4;
  std::string state_path = "view_state.yaml", screenshot_path = "view.png", preset_path;
  std::string status;           // last message, shown in the controls
  bool status_is_error = false;

  // 3D pane
  Texture view3d;
  std::string shown_key, requested_key;
  double last_frame_seconds = 0;
  size_t preview_frames = 0, full_frames = 0;  // shown so far
  render::Image last_full;                      // the last full-resolution frame shown
  double preview_seconds = 0, full_seconds = 0;  // render time of the last of each
  bool dragging_3d = false, hover_mpr = false;

  // MPR panes
  std::array<MprPane, 3> mpr;   // axial, coronal, sagittal
  int roi_edge = -1;            // during an edge drag: 0..3 (column lo, column hi, row lo, row hi)
  int roi_pane = -1;
  std::array<int64_t, 2> roi_anchor{0, 0};
  std::optional<std::array<int64_t, 2>> roi_depth;  // the cube's extent along the pane's normal when a drag began

  // parallel coordinates
  Texture pcp;
  std::string pcp_key;
  texture::PcpFrame pcp_frame;
  std::vector<texture::PcpAxis> pcp_axes;
  enum class PcpDrag { None, Brush, Move } pcp_drag = PcpDrag::None;
  int pcp_axis = -1;
  float pcp_press_y = 0;
  int kmeans_k = 0;             // the k of the next k-means run (0: the state's)

  // lesion table (in the controls): the window position of each row's centre, as last drawn
  std::vector<ImVec2> lesion_rows;
  bool show_centrelines = true;  // the lesions' centrelines over the 3D view
  Texture reading;              // the selected lesion's CPR and cross-section (bottom pane, without features)
  std::string reading_key;

  // transfer-function editor
  std::array<double, 2> tf_range{0, 1};
  std::vector<float> histogram;  // log(1 + count), normalised to [0,1]
  int tf_point = -1;             // the opacity point being dragged
  int tf_color = -1;             // the colour point in the picker
  int tf_color_drag = -1;        // the colour point being dragged
  ImVec2 tf_canvas_min, tf_canvas_size;  // the opacity canvas as last drawn

  // Window position of an opacity (x in HU, alpha) on the TF editor's canvas.
  ImVec2 tf_point_position(double x, double alpha) const {
    return ImVec2(float(tf_canvas_min.x + (x - tf_range[0]) / (tf_range[1] - tf_range[0]) * tf_canvas_size.x),
                  float(tf_canvas_min.y + (1 - alpha) * tf_canvas_size.y));
  }

  void report(const std::string& message, bool error);
  std::string full_key() const;   // the key of the full-resolution frame of the current state
};

std::string view_key(uint64_t scene_version, const render::ViewSettings& v);

void draw_controls(ViewerUi& ui);
void draw_lesion_table(ViewerUi& ui);
void draw_tf_editor(ViewerUi& ui, float width);
void draw_view3d(ViewerUi& ui);
void draw_mpr_panes(ViewerUi& ui);
void draw_pcp(ViewerUi& ui);

// Window position of a value on a parallel-coordinates axis (for the script player).
ImVec2 pcp_point(const ViewerUi& ui, size_t axis, double value);

// A borderless window over `r` that neither moves nor takes focus order; End with ImGui::End().
void begin_pane(const char* name, const Rect& r, bool scroll = false);

}  // namespace stenomap::viewer
