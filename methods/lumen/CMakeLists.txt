# methods/lumen: the lumen-profile stenosis detector (centrelines, cross-sectional lumen
# areas, reference diameters, lesions) and its measure plugin `lumen_profile`.
stenomap_plugin_library(stenomap_lumen
  intensity_model.cpp coronary_mask.cpp centreline_tree.cpp cross_section.cpp lesions.cpp lumen_profile.cpp
  lesion_files.cpp)
target_link_libraries(stenomap_lumen PUBLIC stenomap_volume stenomap_registry stenomap_measures TBB::tbb fmt::fmt)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_lumen)
