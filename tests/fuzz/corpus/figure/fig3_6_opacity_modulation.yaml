# Figure 3.6-like: opacity modulation by the degree of constriction, eq. (3.14).
# Stenosis-based classification with delta = 1.0 (no modulation), 0.6 and 0.3: with
# smaller delta the lumen becomes transparent and the inner constrictions (blue) show.
# Data: as for fig3_5 (three_stenoses.mha and three_stenoses.map.mha under --data). The map
# is the default detector's (lumen_profile), so the stenosis panels classify at its
# T_constrict, 0.45.
title: "Figure 3.6-like: opacity modulation, delta = 1.0, 0.6, 0.3"
panel_size: [320, 320]
backend: gl
panels:
  - caption: "(a) conventional"
    volume: three_stenoses.mha
    tf: ../tf/ccta_coronary.json
    strategy: tf1d
    camera: [0, 15, 1.3]
  - caption: "(b) stenosis-based, delta = 1.0"
    volume: three_stenoses.mha
    map: three_stenoses.map.mha
    tf: ../tf/ccta_coronary.json
    strategy: stenosis
    set: {delta: 1.0, t_constrict: 0.45}
    camera: [0, 15, 1.3]
  - caption: "(c) delta = 0.6"
    volume: three_stenoses.mha
    map: three_stenoses.map.mha
    tf: ../tf/ccta_coronary.json
    strategy: stenosis
    set: {delta: 0.6, t_constrict: 0.45}
    camera: [0, 15, 1.3]
  - caption: "(d) delta = 0.3"
    volume: three_stenoses.mha
    map: three_stenoses.map.mha
    tf: ../tf/ccta_coronary.json
    strategy: stenosis
    set: {delta: 0.3, t_constrict: 0.45}
    camera: [0, 15, 1.3]
