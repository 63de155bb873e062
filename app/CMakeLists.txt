# The CLI: a thin layer over the libraries. Every cmd_*.cpp registers one subcommand
# (see command.h); the libraries come from the STENOMAP_CLI_LIBS global property.
# Plugin libraries are OBJECT libraries (cmake/plugins.cmake) so their registrations
# are linked in.
stenomap_layer(app framework methods phantoms eval reports viewer)
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(stenomap main.cpp cli_parsers.cpp sweep_backend.cpp slurm_scripts.cpp ${command_sources})
get_property(cli_libs GLOBAL PROPERTY STENOMAP_CLI_LIBS)
target_link_libraries(stenomap PRIVATE ${cli_libs} CLI11::CLI11 TBB::tbb)
