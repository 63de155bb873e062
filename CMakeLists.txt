cmake_minimum_required(VERSION 3.25)
# C is required: ITK's HDF5 lookup enables the C language.
project(stenomap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# OpenCV: only core, imgproc and imgcodecs (Debian's per-module -dev packages ship no
# CMake config; the full libopencv-dev would pull in every module).
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(stenomap_opencv INTERFACE)
foreach(m core imgproc imgcodecs)
  find_library(OPENCV_${m}_LIBRARY opencv_${m} REQUIRED)
  target_link_libraries(stenomap_opencv INTERFACE ${OPENCV_${m}_LIBRARY})
endforeach()
target_include_directories(stenomap_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIOMeta ITKIONRRD ITKIONIFTI ITKIOGDCM
  ITKImageStatistics ITKConnectedComponents ITKImageFeature ITKImageGrid
  ITKImageIntensity ITKSmoothing)
find_package(Catch2 2 REQUIRED)
# Include paths and IO factory registration for the few ITK translation units.
include(${ITK_USE_FILE})
# Debian's python3 (numpy, scipy, pandas; the peer tests and the Python module), not a
# pyenv shim earlier on the PATH.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter OPTIONAL_COMPONENTS Development.Module)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Sanitizer builds: `make test-asan` (ASan + UBSan, the whole ctest) and `make fuzz`
# (clang, the libFuzzer harnesses of tests/fuzz with the same sanitizers).
option(STENOMAP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STENOMAP_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; implies STENOMAP_SANITIZE)" OFF)
if(STENOMAP_SANITIZE OR STENOMAP_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STENOMAP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The hot loops (Hessian, measures) use AVX2/FMA where the build machine has them.
set(STENOMAP_SIMD_FLAGS "")
if(EXISTS /proc/cpuinfo)
  file(READ /proc/cpuinfo cpuinfo)
  if(cpuinfo MATCHES " avx2 " AND cpuinfo MATCHES " fma ")
    set(STENOMAP_SIMD_FLAGS -mavx2 -mfma)
  endif()
endif()

# Code version for provenance, refreshed on every build (not only at configure time).
add_custom_target(stenomap_version_file
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/code_version.cpp
          -P ${CMAKE_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/code_version.cpp
  COMMENT "" VERBATIM)

include(cmake/layers.cmake)
include(cmake/plugins.cmake)

# The fuzz build (clang): Debian's ITK 5.2 headers accept GCC only (itk_compiler_detection.h:
# "Unsupported compiler"), so it builds the ITK-free core and the harnesses alone.
if(STENOMAP_FUZZ)
  add_subdirectory(framework)
  add_subdirectory(tests/fuzz)
  return()
endif()

# Each library folder appends its CLI-facing targets to the global property
# STENOMAP_CLI_LIBS; the CLI (added last) links them all.
add_subdirectory(framework)
add_subdirectory(methods)
add_subdirectory(phantoms)
add_subdirectory(eval)
add_subdirectory(reports)
add_subdirectory(viewer)
add_subdirectory(app)
add_subdirectory(python)

enable_testing()
add_subdirectory(tests)
