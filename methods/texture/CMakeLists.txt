# methods/texture: Chapter 4's feature fields (adaptive growing, GLCM, feature table)
# and the parallel-coordinates exploration built on them.
add_library(stenomap_texture STATIC
  running_moments.cpp similarity_tests.cpp adaptive_growing.cpp grey_levels.cpp glcm.cpp
  feature_table.cpp features.cpp)
target_link_libraries(stenomap_texture PUBLIC stenomap_volume stenomap_util TBB::tbb)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_texture)

# The exploration of §4.4 (config, selections, parallel coordinates, outputs) and the
# `multidim` TF strategy; both need the renderer core.
add_library(stenomap_explore STATIC explore_config.cpp selection.cpp parallel_coordinates.cpp exploration.cpp)
target_link_libraries(stenomap_explore PUBLIC stenomap_texture stenomap_render stenomap_io stenomap_config stenomap_opencv PRIVATE yaml-cpp)
stenomap_plugin_library(stenomap_multidim_tf multidim_strategy.cpp)
target_link_libraries(stenomap_multidim_tf PUBLIC stenomap_render)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_explore stenomap_multidim_tf)
