# The demo (`make demo`): the default detector (lumen_profile, docs/method-notes.md) on
# built-in phantoms, scored over a range of detection thresholds (a FROC), reported with
# figures. `--experiment` with measure: stenosis_map runs the seed's method instead.
name: demo
description: "Demo: the lumen-profile detector on built-in phantoms, E_FP / E_FN against T_constrict"
seed: 1
datasets:
  - {phantom: three_stenoses}
  - {phantom: coronary_tree}
  - {suite: test9}
pipeline:
  measure: lumen_profile
sweep:
  axes:
    - {param: scoring.threshold, values: [0.3, 0.4, 0.45, 0.5, 0.6, 0.7]}
scoring:
  scorer: regions
outputs:
  table: {column: scoring.threshold, rows: [E_FP, E_FN]}
