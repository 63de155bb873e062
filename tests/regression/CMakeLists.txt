# CI regression on phantom scores: fails, printing the differences, when a score of the
# default pipeline moves beyond the tolerance stated in phantom_scores.json.
add_test(NAME "regression: default pipeline scores on the regression phantoms match phantom_scores.json"
         COMMAND stenomap --quiet regress --golden ${CMAKE_CURRENT_SOURCE_DIR}/phantom_scores.json
                 --experiment ${PROJECT_SOURCE_DIR}/experiments/regression.yaml)
set_tests_properties("regression: default pipeline scores on the regression phantoms match phantom_scores.json"
                     PROPERTIES TIMEOUT 300)
