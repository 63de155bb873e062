# §3.6.5 (T_sheet, no table in the dissertation): E_FP / E_FN against T_sheet (test9)
# The robust stenosis_map defaults (docs/method-notes.md); only T_sheet varies.
name: table3_sheet
description: "§3.6.5 (T_sheet, no table in the dissertation): E_FP / E_FN against T_sheet (test9)"
datasets: [{suite: test9}]
pipeline:
  measure: stenosis_map
sweep:
  axes:
    - {param: T_sheet, values: [0.15, 0.25, 0.5, 0.75, 0.9]}
scoring:
  scorer: regions
outputs:
  table: {column: T_sheet, rows: [E_FP, E_FN]}
