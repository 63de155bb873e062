stenomap_test(test_phantoms
  SOURCES test_geometry.cpp test_truth.cpp test_determinism.cpp test_spec.cpp test_suites.cpp test_texture.cpp
          test_cli_phantom.cpp
  LIBS stenomap_phantoms)
