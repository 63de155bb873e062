# reports/: tables, plots and the HTML/Markdown report of a sweep folder.
stenomap_layer(reports framework)
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stenomap_reports STATIC ${report_sources})
target_link_libraries(stenomap_reports PUBLIC stenomap_util stenomap_sweep stenomap_render stenomap_opencv)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_reports)
