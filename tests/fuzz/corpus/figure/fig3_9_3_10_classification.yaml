# Figures 3.9 / 3.10-like: conventional against stenosis-based classification on the
# coronary tree phantom; constrictions in blue (C_constrict = (0, 0, 1)), then opacity
# modulation with delta = 0.4 to reveal the inner stenoses.
# Data:
#   stenomap phantom coronary_tree -o out/data
#   stenomap map out/data/coronary_tree.mha -o out/data/coronary_tree.map.mha --u8
#   stenomap figure experiments/figures/fig3_9_3_10_classification.yaml --data out/data -o out/figures
# The map is the default detector's (lumen_profile: the degree on lesion voxels), so the
# stenosis panels classify at its T_constrict, 0.45 (`--measure stenosis_map` and
# t_constrict 0.3 show the seed's map).
title: "Figures 3.9/3.10-like: conventional vs stenosis-based classification (coronary tree)"
# Seen from the front, left and above (azimuth -20, elevation 40): the view in which all
# three significant stenoses of the tree show beside the aorta
# (tests/framework/render/test_figure.cpp checks that each has the constriction colour).
panel_size: [360, 360]
backend: gl
panels:
  - caption: "(a) conventional"
    volume: coronary_tree.mha
    tf: ../tf/ccta_coronary.json
    strategy: tf1d
    camera: [-20, 40, 1.2]
  - caption: "(b) stenosis-based, delta = 1.0"
    volume: coronary_tree.mha
    map: coronary_tree.map.mha
    tf: ../tf/ccta_coronary.json
    strategy: stenosis
    set: {delta: 1.0, t_constrict: 0.45}
    camera: [-20, 40, 1.2]
  - caption: "(c) stenosis-based, delta = 0.4"
    volume: coronary_tree.mha
    map: coronary_tree.map.mha
    tf: ../tf/ccta_coronary.json
    strategy: stenosis
    set: {delta: 0.4, t_constrict: 0.45}
    camera: [-20, 40, 1.2]
