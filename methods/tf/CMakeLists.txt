# methods/tf: classification strategies (PluginKind::TransferFunction) for the ray casters.
stenomap_plugin_library(stenomap_tf tf1d_strategy.cpp stenosis_strategy.cpp)
target_link_libraries(stenomap_tf PUBLIC stenomap_render)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_tf)
