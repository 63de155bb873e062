# The held-out variety12 suite (nodules that narrow nothing, diffuse, ostial, bifurcation
# and short lesions, correlated noise, contrast 300-520 HU): region errors of stenosis_map at its
# T_constrict (0.3). Never used to choose a parameter.
name: variety12_stenosis_map
description: "variety12 (held out): E_FP / E_FN per dataset, stenosis_map"
datasets: [{suite: variety12}]
pipeline:
  measure: stenosis_map
scoring:
  scorer: regions
  params: {threshold: 0.3}
outputs:
  table: {column: dataset, rows: [E_FP, E_FN]}
