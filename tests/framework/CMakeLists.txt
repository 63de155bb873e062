stenomap_test(test_framework
  SOURCES test_volume.cpp test_registry.cpp test_config.cpp test_io.cpp test_dicom.cpp test_results.cpp test_memory_budget.cpp test_run_labelling.cpp
  LIBS stenomap_io stenomap_config)
