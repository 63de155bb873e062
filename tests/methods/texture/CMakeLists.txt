stenomap_test(test_texture
  SOURCES test_moments.cpp test_adaptive_growing.cpp test_glcm.cpp test_features.cpp test_texture_cli.cpp
  LIBS stenomap_texture stenomap_io)
