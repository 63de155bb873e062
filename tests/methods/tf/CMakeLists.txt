stenomap_test(test_tf
  SOURCES test_stenosis_strategy.cpp test_golden_images.cpp
  LIBS stenomap_tf stenomap_render)
