# viewer: `stenomap view`, the interactive explorer (GLFW 3 window, Dear ImGui from
# Debian's libimgui-dev). It shows the renderer core's images and drives the same
# strategies and the Chapter 4 selections; nothing below it depends on it.
stenomap_layer(viewer framework methods/texture)
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

add_library(stenomap_viewer STATIC
  view_state.cpp viewer_session.cpp render_worker.cpp script.cpp
  viewer_ui.cpp controls_pane.cpp lesion_table.cpp lesion_reading.cpp tf_editor.cpp view3d_pane.cpp mpr_panes.cpp pcp_pane.cpp viewer_app.cpp)
target_link_libraries(stenomap_viewer
  PUBLIC stenomap_render stenomap_explore stenomap_texture stenomap_io
  PRIVATE glfw PkgConfig::IMGUI PkgConfig::EPOXY yaml-cpp fmt::fmt Threads::Threads ${CMAKE_DL_LIBS})

set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_viewer)
