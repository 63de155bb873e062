# phantoms/: synthetic CCTA-like data with ground truth. Includes framework/ only.
stenomap_layer(phantoms framework)

# The suite specs are compiled in; editing one re-runs the configure step.
file(GLOB suite_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/suites/*.yaml)
list(SORT suite_files)
set(SUITE_ENTRIES "")
foreach(f ${suite_files})
  get_filename_component(stem ${f} NAME_WE)
  file(READ ${f} text)
  string(APPEND SUITE_ENTRIES "      {\"${stem}\", \"phantoms/suites/${stem}.yaml\", R\"stenomap_suite(${text})stenomap_suite\"},\n")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${suite_files})
configure_file(embedded_suites.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_suites.cpp @ONLY)

# The geometry, sampling and spec code (no registrations).
add_library(stenomap_phantom_core STATIC
  scene.cpp centreline.cpp tube_model.cpp scene_sampler.cpp imaging.cpp rasterizer.cpp dataset_meta.cpp
  coronary_anatomy.cpp yaml_reader.cpp spec.cpp builtin_params.cpp phantom.cpp suite_sources.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_suites.cpp)
target_link_libraries(stenomap_phantom_core PUBLIC stenomap_io stenomap_config Eigen3::Eigen TBB::tbb PRIVATE yaml-cpp)

# The registered built-ins and suites.
stenomap_plugin_library(stenomap_phantoms
  three_stenoses.cpp blob_and_line.cpp coronary_tree.cpp brain_tumor_like.cpp suites.cpp)
target_link_libraries(stenomap_phantoms PUBLIC stenomap_phantom_core)

set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_phantoms)
