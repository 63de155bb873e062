stenomap_test(test_eval
  SOURCES test_labelling_itk.cpp test_region_score.cpp test_segment_score.cpp test_froc.cpp
          test_scorer_plugins.cpp test_cli_score.cpp test_lesion_score.cpp
  LIBS stenomap_eval_plugins stenomap_eval stenomap_config)
# ITK 5.2's ScanlineFilterCommon builds a neighbourhood iterator over an image without a
# buffer (itkConstNeighborhoodIterator.hxx:705, "applying non-zero offset to null
# pointer"): UB inside ITK's headers, instantiated here for the peer filter. Under the
# sanitizers this one file may recover from pointer-overflow, and
# tests/sanitizer/ubsan.supp suppresses that report in ITK's header; any other UB stays fatal.
if(STENOMAP_SANITIZE)
  set_source_files_properties(test_labelling_itk.cpp PROPERTIES COMPILE_OPTIONS "-fsanitize-recover=pointer-overflow")
endif()
