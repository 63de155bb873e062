# eval/: scoring of maps against truth. Includes framework/ only: never methods/ (it
# judges maps without knowing what made them) nor phantoms/ (it reads label volumes).
stenomap_layer(eval framework)
add_library(stenomap_eval STATIC
  physical_ball.cpp detection.cpp region_truth.cpp region_score.cpp
  grid_check.cpp segment_grades.cpp segment_score.cpp froc.cpp input_files.cpp lesion_score.cpp)
target_link_libraries(stenomap_eval PUBLIC stenomap_io stenomap_registry)

# The scorer plugins (`regions`, `segments`); an OBJECT library so the registrations link.
stenomap_plugin_library(stenomap_eval_plugins scorer_plugins.cpp)
target_link_libraries(stenomap_eval_plugins PUBLIC stenomap_eval)

set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_eval_plugins stenomap_eval)
