stenomap_test(test_viewer
  SOURCES test_viewer_session.cpp test_script.cpp test_view_cli.cpp
  LIBS stenomap_viewer stenomap_tf stenomap_multidim_tf stenomap_explore)
