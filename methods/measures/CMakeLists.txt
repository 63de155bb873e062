# methods/measures: Hessian measures as registered plugins (OBJECT library so the
# registrations are linked), and the stenosis-map pipeline.
stenomap_plugin_folder(stenomap_measures)  # every .cpp here: a new plugin is one new file
target_link_libraries(stenomap_measures PUBLIC stenomap_hessian stenomap_registry stenomap_io ${ITK_LIBRARIES})
if(STENOMAP_SIMD_FLAGS)
  target_compile_options(stenomap_measures PRIVATE ${STENOMAP_SIMD_FLAGS})
endif()
# Nothing here reads errno or traps on floating-point exceptions: without them sqrt is
# one instruction and divisions under a select if-convert, so the per-voxel loops (the
# line test of eq. 3.3) vectorise. Results are unchanged (IEEE arithmetic as before).
target_compile_options(stenomap_measures PRIVATE -fno-math-errno -fno-trapping-math)
set_property(GLOBAL APPEND PROPERTY STENOMAP_CLI_LIBS stenomap_measures)
