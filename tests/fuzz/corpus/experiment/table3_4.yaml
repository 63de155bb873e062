# Table 3.4: per-segment sensitivity and PPV (eq. 3.16-3.17) on challenge18, proposed
# method. The baselines are table3_4_frangi.yaml, table3_4_sato.yaml, table3_4_jerman.yaml.
name: table3_4
description: "Table 3.4: per-segment sensitivity and PPV (challenge18), stenosis_map"
datasets: [{suite: challenge18}]
pipeline:
  measure: stenosis_map
scoring:
  scorer: segments
outputs:
  table: {column: dataset, rows: [TP, FP, FN, sensitivity, ppv]}
