stenomap_test(test_lumen
  SOURCES test_cross_section.cpp test_distance_transform.cpp test_lumen_profile.cpp test_cli_lesions.cpp
  LIBS stenomap_lumen stenomap_measures stenomap_phantoms stenomap_io stenomap_render)
