# The CLI: a thin layer over the libraries. Every cmd_*.cpp registers one subcommand
# (see command.h); the libraries come from the STENOMAP_CLI_LIBS global property.
# Plugin libraries are OBJECT libraries (cmake/plugins.cmake) so their registrations
# are linked in.
stenomap_layer(app framework methods phantoms eval reports viewer)
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
get_property(cli_libs GLOBAL PROPERTY STENOMAP_CLI_LIBS)
# The composition root of sweeps (plugins as datasets, measures and scorers), a library
# so that the Python module runs the same sweeps (python/).
add_library(stenomap_sweep_backend STATIC sweep_backend.cpp)
target_link_libraries(stenomap_sweep_backend PUBLIC ${cli_libs} TBB::tbb)
add_executable(stenomap main.cpp cli_parsers.cpp backend_option.cpp slurm_scripts.cpp ${command_sources})
target_link_libraries(stenomap PRIVATE stenomap_sweep_backend ${cli_libs} CLI11::CLI11 TBB::tbb)
