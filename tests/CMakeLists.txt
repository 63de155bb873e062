# Tests mirror the source folders: one Catch2 executable per folder, each test case
# registered with ctest. The Catch2 main is compiled once.
include(Catch)
add_library(stenomap_catch_main STATIC catch_main.cpp)
target_link_libraries(stenomap_catch_main PUBLIC Catch2::Catch2)

# stenomap_test(<name> SOURCES ... LIBS ...)
function(stenomap_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE stenomap_catch_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    STENOMAP_BIN="$<TARGET_FILE:stenomap>"
    STENOMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} stenomap)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600)
endfunction()


# Every tests/<folder>/.../CMakeLists.txt mirrors a source folder.
file(GLOB_RECURSE test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${test_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
