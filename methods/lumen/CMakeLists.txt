# methods/lumen: the lumen-profile stenosis detector (centrelines, cross-sectional lumen
# areas, reference diameters, lesions) and its measure plugin `lumen_profile`.
stenomap_plugin_folder(stenomap_lumen)  # every .cpp here: a new plugin is one new file
target_link_libraries(stenomap_lumen PUBLIC stenomap_volume stenomap_registry stenomap_measures TBB::tbb fmt::fmt)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_lumen)
