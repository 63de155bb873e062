# framework/render: the renderer core (EGL/GL and CPU ray casters, camera, 1-D TF and
# ParaView presets, the classification-strategy interface, MPR and figure layout).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET GLOBAL epoxy)  # GLOBAL: methods/hessian's GL engine links it too
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_library(stenomap_render STATIC
  image.cpp number_list.cpp camera.cpp transfer_function.cpp paraview_preset.cpp classification.cpp
  renderer.cpp cpu_ray_caster.cpp egl_context.cpp gl_compute.cpp compute_backend.cpp gl_gaussian_blur.cpp gl_ray_caster.cpp render_panel.cpp
  scene_inputs.cpp tube_scene.cpp mpr.cpp cpr.cpp cpr_reading.cpp figure_file.cpp figure.cpp)
target_link_libraries(stenomap_render
  PUBLIC stenomap_registry stenomap_io
  PRIVATE PkgConfig::EPOXY OpenGL::EGL OpenGL::OpenGL stenomap_opencv yaml-cpp TBB::tbb)

set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_render)
