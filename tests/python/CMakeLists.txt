# tests/python: pytest over the `stenomap` Python module (python/), against the CLI.
if(NOT TARGET stenomap_python)
  return()
endif()
add_test(NAME "python: import stenomap equals the CLI"
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;STENOMAP_BIN=$<TARGET_FILE:stenomap>")
if(STENOMAP_SANITIZE)
  # A sanitized module in an unsanitized interpreter: the runtimes must be loaded first;
  # the interpreter's own allocations are not ours to check for leaks.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(python_env "${python_env};LD_PRELOAD=${asan}:${ubsan};ASAN_OPTIONS=detect_leaks=0")
endif()
set_tests_properties("python: import stenomap equals the CLI" PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 600)
