# methods/tf: classification strategies (PluginKind::TransferFunction) for the ray casters.
stenomap_plugin_folder(stenomap_tf)  # every .cpp here: a new plugin is one new file
target_link_libraries(stenomap_tf PUBLIC stenomap_render)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_tf)
