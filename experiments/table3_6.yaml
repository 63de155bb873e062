# Table 3.6: E_FP / E_FN against the window size of the constriction pass (test9)
# The robust stenosis_map defaults (docs/method-notes.md); only stenosis_window varies.
name: table3_6
description: "Table 3.6: E_FP / E_FN against the window size of the constriction pass (test9)"
datasets: [{suite: test9}]
pipeline:
  measure: stenosis_map
sweep:
  axes:
    - {param: stenosis_window, values: [5, 7, 9, 11]}
scoring:
  scorer: regions
outputs:
  table: {column: stenosis_window, rows: [E_FP, E_FN]}
