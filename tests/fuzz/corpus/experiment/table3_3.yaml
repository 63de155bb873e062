# Table 3.3: per-dataset E_FP / E_FN on eval10 (one dataset per row of the dissertation's
# table: the same locations, grades and plaque types), robust defaults, T_constrict.
name: table3_3
description: "Table 3.3: stenosis classification errors per dataset (eval10)"
datasets: [{suite: eval10}]
pipeline:
  measure: stenosis_map
scoring:
  scorer: regions
outputs:
  table: {column: dataset, rows: [E_FP, E_FN]}
