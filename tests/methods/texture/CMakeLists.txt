stenomap_test(test_texture
  SOURCES test_moments.cpp test_adaptive_growing.cpp test_glcm.cpp test_features.cpp test_texture_cli.cpp
          test_explore_config.cpp test_selection.cpp test_explore_workflow.cpp
  LIBS stenomap_texture stenomap_explore stenomap_multidim_tf stenomap_io)
