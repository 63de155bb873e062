# Table 3.4 baseline: jerman, its detection threshold (0.7) tuned on test9 with
# tune_jerman.yaml (never on challenge18); per-segment sensitivity and PPV on challenge18.
name: table3_4_jerman
description: "Table 3.4 baseline: jerman (threshold 0.7 from test9), per-segment sensitivity and PPV (challenge18)"
datasets: [{suite: challenge18}]
pipeline:
  measure: jerman
  params: {sigmas: [0.5, 0.875, 1.25]}
scoring:
  scorer: segments
  params: {threshold: 0.7}
outputs:
  table: {column: dataset, rows: [TP, FP, FN, sensitivity, ppv]}
