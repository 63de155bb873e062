# Table 3.9: E_FP / E_FN against the eigenvalue-gradient threshold T_G (test9).
# The robust defaults switch the gradient test off (docs/method-notes.md); here it is on.
name: table3_9
description: "Table 3.9: E_FP / E_FN against T_G, gradient test on (test9)"
datasets: [{suite: test9}]
pipeline:
  measure: stenosis_map
  params: {gradient_test: true}
sweep:
  axes:
    - {param: T_G, values: [0.0005, 0.001, 0.002, 0.003]}
scoring:
  scorer: regions
outputs:
  table: {column: T_G, rows: [E_FP, E_FN]}
