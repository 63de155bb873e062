# FROC of the lumen-profile detector on eval10 (held out): region E_FP against the share
# of truth regions detected, over the detection threshold. With
# froc_eval10_stenosis_map.yaml, one FROC plot of both detectors:
#   stenomap sweep experiments/froc_eval10_lumen_profile.yaml -o out/froc_lp
#   stenomap sweep experiments/froc_eval10_stenosis_map.yaml -o out/froc_sm
#   stenomap report out/froc_lp --compare out/froc_sm
name: froc_eval10_lumen_profile
description: "FROC on eval10 (held out): lumen_profile"
datasets: [{suite: eval10}]
pipeline:
  measure: lumen_profile
scoring:
  scorer: regions
sweep:
  axes:
    - {param: scoring.threshold, values: [0.2, 0.3, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8]}
outputs:
  table: {column: scoring.threshold, rows: [E_FP, E_FN]}
