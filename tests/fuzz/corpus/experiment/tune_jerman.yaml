# Threshold tuning of the jerman baseline on test9 (never on the evaluation set): the scoring
# threshold is swept; the chosen value goes into table3_4_jerman.yaml.
name: tune_jerman
description: "jerman: E_FP / E_FN against the detection threshold (test9)"
datasets: [{suite: test9}]
pipeline:
  measure: jerman
  params: {sigmas: [0.5, 0.875, 1.25]}
sweep:
  axes:
    - {param: scoring.threshold, values: [0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7]}
scoring:
  scorer: regions
outputs:
  table: {column: scoring.threshold, rows: [E_FP, E_FN]}
