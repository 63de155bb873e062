stenomap_test(test_eval
  SOURCES test_labelling_itk.cpp test_region_score.cpp test_segment_score.cpp test_froc.cpp
          test_scorer_plugins.cpp test_cli_score.cpp test_lesion_score.cpp
  LIBS stenomap_eval_plugins stenomap_eval stenomap_config)
