# Table 3.4 baseline: frangi, its detection threshold (0.2) tuned on test9 with
# tune_frangi.yaml (never on challenge18); per-segment sensitivity and PPV on challenge18.
name: table3_4_frangi
description: "Table 3.4 baseline: frangi (threshold 0.2 from test9), per-segment sensitivity and PPV (challenge18)"
datasets: [{suite: challenge18}]
pipeline:
  measure: frangi
  params: {sigmas: [0.5, 0.875, 1.25]}
scoring:
  scorer: segments
  params: {threshold: 0.2}
outputs:
  table: {column: dataset, rows: [TP, FP, FN, sensitivity, ppv]}
