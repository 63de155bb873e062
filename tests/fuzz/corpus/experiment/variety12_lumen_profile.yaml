# The held-out variety12 suite (nodules that narrow nothing, diffuse, ostial, bifurcation
# and short lesions, correlated noise, contrast 300-520 HU): region errors of lumen_profile at its
# T_constrict (0.45). Never used to choose a parameter.
name: variety12_lumen_profile
description: "variety12 (held out): E_FP / E_FN per dataset, lumen_profile"
datasets: [{suite: variety12}]
pipeline:
  measure: lumen_profile
scoring:
  scorer: regions
  params: {threshold: 0.45}
outputs:
  table: {column: dataset, rows: [E_FP, E_FN]}
