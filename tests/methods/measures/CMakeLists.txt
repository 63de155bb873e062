stenomap_test(test_measures
  SOURCES test_measure_invariants.cpp test_eigen_formulas.cpp test_measure_params.cpp test_blob_boundary.cpp test_three_stenoses.cpp
          test_frangi_peer.cpp test_itk_objectness.cpp test_stenosis_map_cache.cpp test_gl_backend.cpp
  LIBS stenomap_measures stenomap_lumen stenomap_phantoms)
