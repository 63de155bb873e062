# framework/: the core every other folder builds on. It includes none of them.
stenomap_layer(framework)
configure_file(util/library_versions.h.in ${CMAKE_BINARY_DIR}/generated/framework/util/library_versions.h @ONLY)

add_library(stenomap_util STATIC
  util/atomic_file.cpp util/folder_lock.cpp util/memory_budget.cpp util/progress.cpp util/provenance.cpp util/results.cpp
  ${CMAKE_BINARY_DIR}/generated/code_version.cpp)
add_dependencies(stenomap_util stenomap_version_file)
target_include_directories(stenomap_util PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(stenomap_util PUBLIC fmt::fmt nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE Eigen3::Eigen yaml-cpp stenomap_opencv)

add_library(stenomap_volume STATIC volume/volume.cpp volume/morphology.cpp volume/distance_transform.cpp volume/gaussian_blur.cpp
            volume/interpolate.cpp volume/hu_check.cpp volume/connectivity.cpp volume/run_labelling.cpp)
target_link_libraries(stenomap_volume PUBLIC stenomap_util)

add_library(stenomap_registry STATIC registry/parameter.cpp registry/registry.cpp)
target_link_libraries(stenomap_registry PUBLIC stenomap_util)

add_library(stenomap_config STATIC config/experiment.cpp config/yaml_reader.cpp)
target_link_libraries(stenomap_config PUBLIC stenomap_registry yaml-cpp)

# The fuzz build (clang) stops here: what follows includes ITK, whose Debian headers
# accept GCC only (CMakeLists.txt, STENOMAP_FUZZ).
if(STENOMAP_FUZZ)
  return()
endif()

# The only ITK-heavy target of the core; keep ITK includes in few files.
add_library(stenomap_io STATIC io/image_io.cpp io/header_check.cpp io/lesion_reading.cpp)
find_package(ZLIB REQUIRED)  # the compressed MetaImage check (zlib1g-dev)
target_link_libraries(stenomap_io PUBLIC stenomap_volume ${ITK_LIBRARIES} PRIVATE ZLIB::ZLIB)

add_library(stenomap_sweep STATIC sweep/sweep_plan.cpp sweep/sweep_runner.cpp)
target_link_libraries(stenomap_sweep PUBLIC stenomap_config stenomap_volume)

set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_io stenomap_config stenomap_sweep)

# The renderer core (OpenGL/EGL and the CPU reference) lives in its own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
