# Table 3.4 with the lumen-profile detector: per-segment sensitivity and PPV on
# challenge18 (held out), at the detector's T_constrict (0.45), chosen on test9 (tune_lumen_profile.yaml and `stenomap bench lesions --suite test9`).
name: table3_4_lumen_profile
description: "Table 3.4: per-segment sensitivity and PPV (challenge18), lumen_profile"
datasets: [{suite: challenge18}]
pipeline:
  measure: lumen_profile
scoring:
  scorer: segments
  params: {threshold: 0.45}
outputs:
  table: {column: dataset, rows: [TP, FP, FN, sensitivity, ppv]}
