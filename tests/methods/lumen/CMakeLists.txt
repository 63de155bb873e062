stenomap_test(test_lumen
  SOURCES test_arc_deconvolution.cpp test_blurred_disc.cpp test_centreline_tree.cpp test_cross_section.cpp test_section_deconvolution.cpp test_volume_deconvolution.cpp test_distance_transform.cpp test_lumen_profile.cpp test_lesions.cpp test_cli_lesions.cpp test_lumen_centring.cpp test_ostium_extension.cpp
  LIBS stenomap_lumen stenomap_measures stenomap_phantoms stenomap_io stenomap_render)

# Healthy vessels read to the phantom's lumen mask (scripts/healthy_diameters.py, which
# reads images with the project's Python module), on a scan whose noise makes fragments
# in tissue; Debian's python3 with numpy and scipy.
if(TARGET stenomap_python AND NOT STENOMAP_SANITIZE)  # a sanitized module needs its runtimes preloaded (tests/python)
  add_test(NAME "test_lumen: healthy 2.5-4 mm vessels read within 0.93-1.03 of the phantom's lumen mask"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/healthy_calibration.py $<TARGET_FILE:stenomap>
                   ${CMAKE_CURRENT_SOURCE_DIR}/healthy_calibration.yaml ${CMAKE_CURRENT_BINARY_DIR}/healthy_calibration)
  set_tests_properties("test_lumen: healthy 2.5-4 mm vessels read within 0.93-1.03 of the phantom's lumen mask"
                       PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
