stenomap_test(test_render
  SOURCES test_transfer_function.cpp test_camera.cpp test_ray_casters.cpp test_mpr.cpp test_cpr.cpp test_figure.cpp
          test_render_cli.cpp test_gl_gaussian_blur.cpp
  LIBS stenomap_render stenomap_tf)
