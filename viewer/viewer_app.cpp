#include "viewer/viewer_app.h"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <thread>

#include "framework/render/paraview_preset.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/results.h"
#include "viewer/viewer_ui.h"

namespace stenomap::viewer {
namespace {

std::string glfw_error;

void on_glfw_error(int, const char* message) { glfw_error = message ? message : "unknown GLFW error"; }

// The GLFW window and its OpenGL 4.5 core context, current on this thread.
class Window {
 public:
  Window(int width, int height, const std::string& title, bool resizable) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit())
      throw runtime_error("stenomap view", fmt::format("cannot open the display '{}': {}", std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "", glfw_error));
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_RESIZABLE, resizable ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw runtime_error("stenomap view", "cannot create a window with OpenGL 4.5: " + glfw_error);
    }
    glfwMakeContextCurrent(window_);
    glfwFocusWindow(window_);  // Dear ImGui's GLFW backend reads the pointer only while the window has focus
  }
  ~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

class ImGuiSession {
 public:
  explicit ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0;
    style.WindowBorderSize = 0;
    style.WindowPadding = ImVec2(6, 6);
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450");
  }
  ~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
};

// ---- scripted input

struct MouseFrame {
  ImVec2 pos{-FLT_MAX, -FLT_MAX};
  std::array<bool, 3> down{false, false, false};
  float wheel = 0;
};

class ScriptPlayer {
 public:
  explicit ScriptPlayer(const Script& script) : script_(script) {}

  // Positions are whole pixels, as a real pointer's (ImGui floors what it is given).
  MouseFrame mouse() const {
    if (frames_.empty()) return MouseFrame{};
    MouseFrame m = frames_.front();
    if (m.pos.x > -FLT_MAX) m.pos = ImVec2(std::round(m.pos.x), std::round(m.pos.y));
    return m;
  }
  bool done() const { return next_ >= script_.actions.size() && frames_.empty() && wait_ == 0; }

  // Called once a frame has been drawn; `settled` says the 3D pane shows the final image.
  void step(ViewerUi& ui, bool settled, const std::function<void(const std::string&)>& screenshot) {
    if (!frames_.empty()) frames_.pop_front();
    if (wait_ > 0) --wait_;
    if (!frames_.empty() || wait_ > 0 || next_ >= script_.actions.size()) return;
    const ScriptAction& a = script_.actions[next_];
    using K = ScriptAction::Kind;
    // Each action starts from the final image of the state before it, as a user who
    // waits for the view would; so a drag shows previews however slow the full frame.
    if (a.kind != K::Wait && !settled) return;  // try again next frame
    ++next_;
    try {
      run(ui, a, screenshot);
    } catch (const Error& e) {
      throw usage_error(script_.where(a), e.reason());
    } catch (const std::exception& e) {
      throw usage_error(script_.where(a), e.what());
    }
  }

 private:
  void run(ViewerUi& ui, const ScriptAction& a, const std::function<void(const std::string&)>& screenshot) {
    using K = ScriptAction::Kind;
    ViewerSession& s = ui.session;
    const Geometry& g = s.intensity().geometry();
    switch (a.kind) {
      case K::Set:
        for (const auto& [key, value] : a.set) set(s, key, value);
        wait_ = 2;
        break;
      case K::Drag:
        drag(pane_rect(ui, a.pane).at(a.from[0], a.from[1]), pane_rect(ui, a.pane).at(a.to[0], a.to[1]), a.button);
        break;
      case K::Click:
        click(pane_rect(ui, a.pane).at(a.from[0], a.from[1]), a.button);
        break;
      case K::Scroll: {
        ImVec2 p = pane_rect(ui, a.pane).at(a.from[0], a.from[1]);
        MouseFrame hover{p};
        frames_.insert(frames_.end(), {hover, hover});
        for (int i = 0; i < std::abs(a.count); ++i) {
          MouseFrame f{p};
          f.wheel = a.count > 0 ? 1.f : -1.f;
          frames_.push_back(f);
        }
        frames_.insert(frames_.end(), {hover, MouseFrame{}});
        break;
      }
      case K::Brush: {
        size_t axis = pcp_axis(ui, a.axis);
        drag(pcp_point(ui, axis, a.from[0]), pcp_point(ui, axis, a.to[0]), 0);
        break;
      }
      case K::Roi: {
        const MprPane& p = ui.mpr[mpr_index(a.pane)];
        drag(p.window_of(g, a.from[0], a.from[1]), p.window_of(g, a.to[0], a.to[1]), 1);
        break;
      }
      case K::Crosshair:
        click(ui.mpr[mpr_index(a.pane)].window_of(g, a.from[0], a.from[1]), 0);
        break;
      case K::Invert: {
        size_t axis = pcp_axis(ui, a.axis);
        const Rect& r = ui.layout.pcp;
        click(ImVec2(float(r.x + ui.pcp_frame.axis_x[axis]), float(r.y + ui.pcp_frame.y(0.5))), 1);
        break;
      }
      case K::TfPoint: {
        const auto& points = s.state().panel.tf.opacity;
        if (size_t(a.count) >= points.size())
          throw usage_error("tf_point.index", fmt::format("the TF has {} opacity points", points.size()));
        const auto& p = points[size_t(a.count)];
        const Rect& c = ui.layout.controls;
        if (ui.tf_canvas_min.y < c.y || ui.tf_canvas_min.y + ui.tf_canvas_size.y > c.y + c.h)
          throw usage_error("tf_point", "the TF editor is not inside the visible controls (a larger --size shows more of them)");
        drag(ui.tf_point_position(p.x, p.alpha), ui.tf_point_position(a.to[0], a.to[1]), 0);
        break;
      }
      case K::KMeans:
        s.run_kmeans(a.count);
        s.select_cluster(a.cluster);
        wait_ = 2;
        break;
      case K::Wait:
        wait_ = a.count;
        break;
      case K::SaveState:
        s.save(a.path);
        break;
      case K::Screenshot:
        screenshot(a.path);
        break;
      case K::Lesion: {
        const size_t row = size_t(a.count) - 1;
        if (row >= ui.lesion_rows.size())
          throw usage_error("lesion", fmt::format("the lesion table shows {} rows", ui.lesion_rows.size()));
        click(ui.lesion_rows[row], 0);  // the real row, through ImGui's input, as a mouse would
        wait_ = 2;
        break;
      }
    }
  }

  static void set(ViewerSession& s, const std::string& key, const std::string& value) {
    auto number = [&] {
      try {
        size_t used = 0;
        double v = std::stod(value, &used);
        if (used == value.size()) return v;
      } catch (const std::exception&) {
      }
      throw usage_error("set." + key, fmt::format("expected a number, found '{}'", value));
    };
    auto flag = [&] {
      if (value == "true") return true;
      if (value == "false") return false;
      throw usage_error("set." + key, fmt::format("expected true or false, found '{}'", value));
    };
    render::ViewSettings& v = s.view();
    if (key == "strategy") s.set_strategy(value);
    else if (key == "tf") s.set_tf(render::read_paraview_preset(value));
    else if (key == "step") v.step_voxels = float(number());
    else if (key == "shading") v.shading.enabled = flag();
    else if (key == "perspective") v.camera.perspective = flag();
    else if (key == "camera") {
      render::Camera c = render::Camera::parse(value, "set.camera");
      v.camera.azimuth_deg = c.azimuth_deg, v.camera.elevation_deg = c.elevation_deg, v.camera.zoom = c.zoom;
    } else if (key == "window") s.set_window_level(number(), s.state().level);
    else if (key == "level") s.set_window_level(s.state().window, number());
    else if (key == "clip_to_roi") s.set_clip_to_roi(flag());
    else if (key == "follow_crosshair") s.set_follow_crosshair(flag());
    else {
      try {
        s.set_parameter(key, value);
      } catch (const ParamProblem& p) {
        throw usage_error("set." + p.key, p.message);
      }
    }
  }

  void drag(ImVec2 from, ImVec2 to, int button) {
    MouseFrame hover{from};
    frames_.insert(frames_.end(), {hover, hover});
    const int steps = 12;
    for (int i = 0; i <= steps; ++i) {
      float t = float(i) / steps;
      MouseFrame f{ImVec2(from.x + t * (to.x - from.x), from.y + t * (to.y - from.y))};
      f.down[size_t(button)] = true;
      frames_.push_back(f);
    }
    MouseFrame held{to};
    held.down[size_t(button)] = true;
    frames_.insert(frames_.end(), {held, MouseFrame{to}, MouseFrame{}});
  }

  void click(ImVec2 at, int button) {
    MouseFrame hover{at}, press{at};
    press.down[size_t(button)] = true;
    frames_.insert(frames_.end(), {hover, hover, press, hover, MouseFrame{}});
  }

  static const Rect& pane_rect(const ViewerUi& ui, const std::string& pane) {
    if (pane == "3d") return ui.layout.view3d;
    if (pane == "pcp") return ui.layout.pcp;
    return ui.layout.mpr[mpr_index(pane)];
  }
  static size_t mpr_index(const std::string& pane) { return pane == "axial" ? 0 : pane == "coronal" ? 1 : 2; }
  static size_t pcp_axis(const ViewerUi& ui, const std::string& name) {
    if (!ui.session.features()) throw usage_error("axis", "the parallel coordinates need a feature table (--features)");
    for (size_t i = 0; i < ui.pcp_axes.size(); ++i)
      if (ui.pcp_axes[i].name == name) return i;
    std::vector<std::string> names;
    for (const auto& a : ui.pcp_axes) names.push_back(a.name);
    throw usage_error("axis", fmt::format("no axis '{}' (axes: {})", name, fmt::join(names, ", ")));
  }

  const Script& script_;
  size_t next_ = 0;
  std::deque<MouseFrame> frames_;
  int wait_ = 2;  // let the first frames lay out the panes
};

// The back buffer as drawn this frame, top row first.
render::Image read_window(GLFWwindow* window) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  std::vector<uint8_t> rgb(size_t(w) * h * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  render::Image image(w, h);
  for (int y = 0; y < h; ++y) std::memcpy(image.pixel(0, y), rgb.data() + size_t(h - 1 - y) * w * 3, size_t(w) * 3);
  return image;
}

nlohmann::json rect_json(const Rect& r) { return {r.x, r.y, r.w, r.h}; }

// The window as a PNG, and beside it <png>.json with the panes' rectangles (x, y, w, h).
void write_screenshot(GLFWwindow* window, const ViewerUi& ui, const std::string& path) {
  if (auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) ensure_directory(dir.string());
  render::write_png(read_window(window), path);
  const Layout& l = ui.layout;
  nlohmann::json panes{{"controls", rect_json(l.controls)}, {"3d", rect_json(l.view3d)}, {"axial", rect_json(l.mpr[0])},
                       {"coronal", rect_json(l.mpr[1])},    {"sagittal", rect_json(l.mpr[2])}, {"pcp", rect_json(l.pcp)}};
  write_result_json(path + ".json", {{"image", path}, {"window", {l.width, l.height}}, {"panes", panes},
                                     {"renderer", ui.worker.describe()},
                                     {"frames", {{"preview", ui.preview_frames}, {"full", ui.full_frames},
                                                 {"last_preview_ms", 1000 * ui.preview_seconds},
                                                 {"last_full_ms", 1000 * ui.full_seconds}}}},
                    {{"state", view_state_yaml(ui.session.state())}});
}

}  // namespace

void require_display() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x || !*x) && (!wayland || !*wayland))
    throw runtime_error("stenomap view",
                        "no display (DISPLAY is not set): run it in a desktop session or under xvfb-run; "
                        "`stenomap figure <state.yaml>` renders a saved view without a window");
}

int run_viewer(ViewerSession& session, const ViewerOptions& options) {
  require_display();
  const render::ViewSettings& view = session.view();
  Layout layout = make_layout(view.width, view.height);
  const bool scripted = options.script || !options.screenshot.empty();
  // A scripted run keeps the state's pane size; interactively the 3D pane follows the window.
  Window window(layout.width, layout.height,
                "stenomap view - " + std::filesystem::path(session.state().panel.volume).filename().string(), !scripted);
  ImGuiSession imgui(window.get());
  RenderWorker worker(options.backend, [] { glfwPostEmptyEvent(); });
  ViewerUi ui{session, worker, layout};
  if (!scripted) {
    const Layout smallest = make_layout(160, 192);
    glfwSetWindowSizeLimits(window.get(), smallest.width, smallest.height, GLFW_DONT_CARE, GLFW_DONT_CARE);
  }
  ui.preview_scale = std::max(1, options.preview_scale);
  ui.state_path = options.state_path;
  const Script no_actions;
  std::optional<ScriptPlayer> player;
  if (scripted) {
    player.emplace(options.script ? *options.script : no_actions);
    ImGui::GetIO().MouseDoubleClickTime = 0;  // scripted clicks in one place stay single clicks
  }
  bool screenshot_done = options.screenshot.empty();
  glfwSwapInterval(scripted ? 0 : 1);

  while (!glfwWindowShouldClose(window.get())) {
    if (scripted) glfwPollEvents();
    else glfwWaitEventsTimeout(0.5);
    if (!scripted) {
      int ww = 0, wh = 0;
      glfwGetWindowSize(window.get(), &ww, &wh);
      if (ww > 0 && wh > 0 && (ww != ui.layout.width || wh != ui.layout.height)) {
        const auto size = view_size_for_window(ww, wh);
        session.view().width = size[0];
        session.view().height = size[1];
        ui.layout = make_layout(size[0], size[1]);
      }
    }
    if (auto frame = worker.take()) {
      const bool preview = frame->image.width != ui.layout.view3d.w || frame->image.height != ui.layout.view3d.h;
      ui.view3d.upload(frame->image, preview);
      ++(preview ? ui.preview_frames : ui.full_frames);
      if (!preview) ui.last_full = frame->image;
      (preview ? ui.preview_seconds : ui.full_seconds) = frame->seconds;
      ui.shown_key = frame->key;
      ui.last_frame_seconds = frame->seconds;
    }
    std::string fatal;  // in a scripted run, what stops it (after this frame is complete)
    if (std::string e = worker.error(); !e.empty()) {
      if (e != ui.status) ui.report(e, true);
      if (player) fatal = e;
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (player) {  // scripted input replaces the real mouse
      ImGuiIO& io = ImGui::GetIO();
      MouseFrame m = player->mouse();
      io.MousePos = m.pos;
      for (int b = 0; b < 3; ++b) io.MouseDown[b] = m.down[size_t(b)];
      io.MouseWheel = m.wheel;
      io.MouseWheelH = 0;
    }
    ImGui::NewFrame();
    draw_controls(ui);
    draw_mpr_panes(ui);
    draw_view3d(ui);
    draw_pcp(ui);

    // Ask for the frame the 3D pane should show: a preview while input is held.
    const std::string full = ui.full_key();
    if (ui.shown_key != full && ui.requested_key != full) {
      const bool interacting = ui.dragging_3d || ImGui::IsAnyItemActive();
      render::ViewSettings v = session.view();
      if (interacting && ui.preview_scale > 1) {
        v.width = std::max(8, v.width / ui.preview_scale);
        v.height = std::max(8, v.height / ui.preview_scale);
      }
      std::string key = view_key(session.scene_version(), v);
      if (key != ui.requested_key) {
        ui.requested_key = key;
        try {
          worker.request({session.scene(), session.scene_version(), v, key});
        } catch (const std::exception& e) {
          ui.report(e.what(), true);
          if (player) fatal = e.what();
        }
      }
    }

    ImGui::Render();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window.get(), &fw, &fh);
    glViewport(0, 0, fw, fh);
    glClearColor(0.08f, 0.08f, 0.09f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!fatal.empty()) throw runtime_error("stenomap view", "the 3D view cannot be rendered: " + fatal);

    if (player) {
      const bool settled = ui.shown_key == full && worker.idle() && !ImGui::IsAnyItemActive();
      player->step(ui, settled, [&](const std::string& path) { write_screenshot(window.get(), ui, path); });
      if (player->done() && !screenshot_done && settled) {
        write_screenshot(window.get(), ui, options.screenshot);
        screenshot_done = true;
      }
      if (player->done() && screenshot_done) break;
      if (!worker.idle()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    glfwSwapBuffers(window.get());
  }
  return 0;
}

}  // namespace stenomap::viewer
