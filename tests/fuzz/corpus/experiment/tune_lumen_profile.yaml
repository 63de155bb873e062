# Tuning of the lumen-profile detector on test9 only (eval10 and challenge18 are held
# out): region errors E_FP / E_FN against the detection threshold.
name: tune_lumen_profile
description: "lumen_profile: E_FP / E_FN against the detection threshold (test9)"
datasets: [{suite: test9}]
pipeline:
  measure: lumen_profile
scoring:
  scorer: regions
sweep:
  axes:
    - {param: scoring.threshold, values: [0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7]}
outputs:
  table: {column: scoring.threshold, rows: [E_FP, E_FN]}
