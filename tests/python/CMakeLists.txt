# tests/python: pytest over the `stenomap` Python module (python/), against the CLI.
if(NOT TARGET stenomap_python)
  return()
endif()
add_test(NAME "python: import stenomap equals the CLI"
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties("python: import stenomap equals the CLI" PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;STENOMAP_BIN=$<TARGET_FILE:stenomap>" TIMEOUT 600)
