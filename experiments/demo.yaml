# The demo (`make demo`): the default stenosis map on built-in phantoms, scored over a
# range of detection thresholds (a FROC), reported with figures.
name: demo
description: "Demo: the stenosis map (robust defaults) on built-in phantoms, E_FP / E_FN against T_constrict"
seed: 1
datasets:
  - {phantom: three_stenoses}
  - {phantom: coronary_tree}
  - {suite: test9}
pipeline:
  measure: stenosis_map
sweep:
  axes:
    - {param: scoring.threshold, values: [0.1, 0.2, 0.3, 0.4, 0.5, 0.7]}
scoring:
  scorer: regions
outputs:
  table: {column: scoring.threshold, rows: [E_FP, E_FN]}
