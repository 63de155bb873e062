# Table 3.4 baseline: sato, its detection threshold (0.02) tuned on test9 with
# tune_sato.yaml (never on challenge18); per-segment sensitivity and PPV on challenge18.
name: table3_4_sato
description: "Table 3.4 baseline: sato (threshold 0.02 from test9), per-segment sensitivity and PPV (challenge18)"
datasets: [{suite: challenge18}]
pipeline:
  measure: sato
  params: {sigmas: [0.5, 0.875, 1.25]}
scoring:
  scorer: segments
  params: {threshold: 0.02}
outputs:
  table: {column: dataset, rows: [TP, FP, FN, sensitivity, ppv]}
