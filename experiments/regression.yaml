# The CI regression set: the default pipeline on a small, fast phantom set. Its scores
# are kept in tests/regression/phantom_scores.json (`stenomap regress --update`).
name: regression
description: "Default stenosis_map scores on the regression phantoms"
seed: 1
datasets:
  - {phantom: three_stenoses}
  - {phantom: coronary_tree}
  - {suite: test9}
pipeline:
  measure: stenosis_map
scoring:
  scorer: regions
outputs:
  table: {column: dataset, rows: [E_FP, E_FN]}
