# methods/texture: Chapter 4's feature fields (adaptive growing, GLCM, feature table)
# and the parallel-coordinates exploration built on them.
add_library(stenomap_texture STATIC
  running_moments.cpp similarity_tests.cpp adaptive_growing.cpp grey_levels.cpp glcm.cpp
  feature_table.cpp features.cpp)
target_include_directories(stenomap_texture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stenomap_texture PUBLIC stenomap_volume stenomap_util TBB::tbb)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_texture)
