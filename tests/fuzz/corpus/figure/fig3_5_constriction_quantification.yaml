# Figure 3.5-like: constriction quantification on the three-stenosis phantom.
# (a) DVR of the phantom, (b) its central slices with the stenosis map overlaid,
# (c) the stenosis map itself rendered with higher degree in brighter green.
# Data (see docs/rendering.md):
#   stenomap phantom three_stenoses -o out/data
#   stenomap map out/data/three_stenoses.mha -o out/data/three_stenoses.map.mha --u8
#   stenomap figure experiments/figures/fig3_5_constriction_quantification.yaml --data out/data -o out/figures
# The map is the default detector's (lumen_profile: the degree on lesion voxels), so the
# stenosis panels classify at its T_constrict, 0.45 (`--measure stenosis_map` and
# t_constrict 0.3 show the seed's map).
title: "Figure 3.5-like: constriction quantification (50 %, 70 %, 90 % obstruction)"
panel_size: [320, 320]
backend: gl
panels:
  - caption: "(a) DVR of the phantom"
    volume: three_stenoses.mha
    tf: ../tf/ccta_coronary.json
    strategy: tf1d
    camera: [0, 15, 1.3]
  - caption: "(b) central slices, map in green"
    kind: mpr
    volume: three_stenoses.mha
    map: three_stenoses.map.mha
    window: 800
    level: 200
  - caption: "(c) stenosis map, brighter = higher degree"
    volume: three_stenoses.map.mha
    volume_is_map: true
    tf: ../tf/stenosis_degree_green.json
    strategy: tf1d
    camera: [0, 15, 1.3]
