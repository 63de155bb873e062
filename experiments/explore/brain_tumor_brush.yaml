# Figure 4.9 (C): brushing the texture axes of the brain_tumor_like phantom; the brushed
# voxels are red in render.png. Run:
#   stenomap explore --config experiments/explore/brain_tumor_brush.yaml -o out/explore_brush
name: brain_tumor_brush
seed: 1
dataset: {phantom: brain_tumor_like}
tf1d:
  opacity: [[20, 0], [30, 0.25], [180, 0.25], [190, 0]]
  colors: [[20, 0.8, 0.75, 0.7], [190, 1.0, 0.95, 0.9]]
features: {r_max: 6, alpha_normality: 0.05, alpha_similarity: 0.05, discretisation: bin_number, bins: 16, aggregation: merged}
axes: [radius, mean, std, energy, contrast, correlation, homogeneity, entropy, idm]
selection:
  method: brush
  brush: {correlation: [0.45, 1], energy: [0, 0.1]}
highlight: [1, 0, 0]
context_opacity: 0.15
render: {width: 384, height: 384, camera: "30,20,1", backend: cpu}
