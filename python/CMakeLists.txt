# python/: the `stenomap` Python module (pybind11; docs/python.md). It sits on top, beside
# the commands: framework, methods, phantoms, eval, and the sweeps' composition root of app/. Built against Debian's python3
# (/usr/bin/python3, which has numpy), into build/python/.
stenomap_layer(python framework methods phantoms eval app)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "pybind11 or the Python headers not found (Debian: pybind11-dev, python3-dev): no Python module")
  return()
endif()
pybind11_add_module(stenomap_python stenomap_module.cpp)
set_target_properties(stenomap_python PROPERTIES OUTPUT_NAME stenomap LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
get_property(cli_libs GLOBAL PROPERTY STENOMAP_CLI_LIBS)
target_link_libraries(stenomap_python PRIVATE stenomap_sweep_backend ${cli_libs})
