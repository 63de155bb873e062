#pragma once
// The window of `stenomap view`: GLFW 3 with an OpenGL 4.5 context and Dear ImGui. The 3D
// pane shows what the renderer of `stenomap render` draws (the same RenderScene, strategy
// and ray caster, on a worker thread): a preview at 1/preview_scale of the resolution
// while the mouse drags or a control is held, the full image once the input is idle.
#include <optional>
#include <string>

#include "viewer/script.h"
#include "viewer/viewer_session.h"

namespace stenomap::viewer {

struct ViewerOptions {
  render::Backend backend = render::Backend::Gl;
  int preview_scale = 4;
  std::optional<Script> script;        // replayed, then the viewer exits
  std::string screenshot;              // written once the 3D pane is final, then the viewer exits
  std::string state_path = "view_state.yaml";  // the Save-state button's file
};

// A runtime error with one line when there is no display to open a window on.
void require_display();

// Runs until the window closes (or the script and screenshot are done); returns the exit code.
int run_viewer(ViewerSession& session, const ViewerOptions& options);

}  // namespace stenomap::viewer
