# Table 3.7: E_FP / E_FN against T_blob (test9)
# The robust stenosis_map defaults (docs/method-notes.md); only T_blob varies.
name: table3_7
description: "Table 3.7: E_FP / E_FN against T_blob (test9)"
datasets: [{suite: test9}]
pipeline:
  measure: stenosis_map
sweep:
  axes:
    - {param: T_blob, values: [0.25, 0.3, 0.35, 0.4, 0.45]}
scoring:
  scorer: regions
outputs:
  table: {column: T_blob, rows: [E_FP, E_FN]}
