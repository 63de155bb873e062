# Table 3.5: E_FP / E_FN against the window size of the tube pass (test9)
# The robust stenosis_map defaults (docs/method-notes.md); only vessel_window varies.
name: table3_5
description: "Table 3.5: E_FP / E_FN against the window size of the tube pass (test9)"
datasets: [{suite: test9}]
pipeline:
  measure: stenosis_map
sweep:
  axes:
    - {param: vessel_window, values: [9, 11, 13, 15]}
scoring:
  scorer: regions
outputs:
  table: {column: vessel_window, rows: [E_FP, E_FN]}
