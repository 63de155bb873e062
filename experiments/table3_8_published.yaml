# Table 3.8 with the method as literally published (stenosis_map_published): no repairs.
name: table3_8_published
description: "Table 3.8, published method: E_FP / E_FN against T_noise (test9)"
datasets: [{suite: test9}]
pipeline:
  measure: stenosis_map_published
sweep:
  axes:
    - {param: T_noise, values: [0.0025, 0.0035, 0.0045]}
scoring:
  scorer: regions
outputs:
  table: {column: T_noise, rows: [E_FP, E_FN]}
