# Table 3.3 with the lumen-profile detector: per-dataset E_FP / E_FN on eval10 (held out),
# the region scorer at the detector's T_constrict (0.45, chosen on test9: the plateau of the test9 FROC).
name: table3_3_lumen_profile
description: "Table 3.3: stenosis classification errors per dataset (eval10), lumen_profile"
datasets: [{suite: eval10}]
pipeline:
  measure: lumen_profile
scoring:
  scorer: regions
  params: {threshold: 0.45}
outputs:
  table: {column: dataset, rows: [E_FP, E_FN]}
