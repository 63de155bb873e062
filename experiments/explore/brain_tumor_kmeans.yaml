# Figure 4.10: automatic classification of the brain_tumor_like phantom. The tumour-like
# region has the tissue's mean intensity, so the 1D TF shows both alike; k-means with
# k = 4 on the statistical and texture features finds it. Run:
#   stenomap explore --config experiments/explore/brain_tumor_kmeans.yaml -o out/explore_kmeans
name: brain_tumor_kmeans
seed: 1
dataset: {phantom: brain_tumor_like}
tf1d:                                  # the 1D TF of Figure 4.9 (A): all of the head's tissue
  opacity: [[20, 0], [30, 0.25], [180, 0.25], [190, 0]]
  colors: [[20, 0.8, 0.75, 0.7], [190, 1.0, 0.95, 0.9]]
features: {r_max: 6, alpha_normality: 0.05, alpha_similarity: 0.05, discretisation: bin_number, bins: 16, aggregation: merged}
axes: [radius, mean, std, energy, contrast, correlation, homogeneity, entropy, idm]
selection:
  method: kmeans
  k: 4
  on: [correlation, energy, entropy]
  cluster: highest:correlation         # the coarse texture: neighbours alike, many grey levels
highlight: [1, 0, 0]
context_opacity: 0.15
render: {width: 384, height: 384, camera: "30,20,1", backend: cpu}
