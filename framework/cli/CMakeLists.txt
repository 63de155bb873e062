# The CLI: a thin layer over the libraries. Plugin libraries are OBJECT libraries
# (see cmake/plugins.cmake) so their registrations are linked in.
add_executable(stenomap
  main.cpp cmd_info.cpp cmd_convert.cpp cmd_list.cpp cmd_validate.cpp cmd_demo.cpp)
target_link_libraries(stenomap PRIVATE stenomap_io stenomap_config CLI11::CLI11 TBB::tbb)
