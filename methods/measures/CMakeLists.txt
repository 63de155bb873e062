# methods/measures: Hessian measures as registered plugins (OBJECT library so the
# registrations are linked), and the stenosis-map pipeline.
stenomap_plugin_library(stenomap_measures
  measure.cpp preprocessing.cpp stenosis_map.cpp line_similarity.cpp constriction_measure.cpp
  line_components.cpp multiscale.cpp frangi.cpp sato.cpp jerman.cpp itk_objectness.cpp)
target_link_libraries(stenomap_measures PUBLIC stenomap_hessian stenomap_registry stenomap_io ${ITK_LIBRARIES})
if(STENOMAP_SIMD_FLAGS)
  target_compile_options(stenomap_measures PRIVATE ${STENOMAP_SIMD_FLAGS})
endif()
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_measures)
