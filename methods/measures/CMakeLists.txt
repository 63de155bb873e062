# methods/measures: Hessian measures as registered plugins (OBJECT library so the
# registrations are linked), and the stenosis-map pipeline.
stenomap_plugin_folder(stenomap_measures)  # every .cpp here: a new plugin is one new file
target_link_libraries(stenomap_measures PUBLIC stenomap_hessian stenomap_registry stenomap_io ${ITK_LIBRARIES})
if(STENOMAP_SIMD_FLAGS)
  target_compile_options(stenomap_measures PRIVATE ${STENOMAP_SIMD_FLAGS})
endif()
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_measures)
