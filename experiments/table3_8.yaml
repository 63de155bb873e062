# Table 3.8: constriction detection error with varying T_noise (eq. 3.3), on test9.
name: table3_8
description: "Table 3.8: E_FP / E_FN against T_noise (test9, mean over datasets)"
datasets: [{suite: test9}]
pipeline:
  measure: stenosis_map
sweep:
  axes:
    - {param: T_noise, values: [0.0025, 0.0035, 0.0045, 0.008, 0.012, 0.016]}
scoring:
  scorer: regions
outputs:
  table: {column: T_noise, rows: [E_FP, E_FN]}
