# plaque_hu5: one 50 % non-calcified stenosis (5 mm, concentric) in a ~2 mm D1 and one in a
# ~2.8 mm mid LAD, with the plaque at -90, 0, 45 (the generator's default), 80 and 120 HU;
# test9_06's voxels (0.36 x 0.36 x 0.45 mm), noise (25 HU, 0.3 mm correlated) and PSF (0.4 mm).
# Made on 2026-12-18 (eleventh session) to measure how the non-calcified plaque's own level
# moves the degree of a stenosis whose plaque is thinner than the blur (docs/lumen-profile.md,
# "Known limits"). No parameter was chosen on it:
#   stenomap bench lesions --suite experiments/phantoms/plaque_hu5.yaml --seed 1 2 3 -v
datasets:
  - name: plaque_m90
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    plaque: {noncalcified_hu: -90}
    stenoses:
      - {vessel: D1, at: 0.7, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
  - name: plaque_0
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    plaque: {noncalcified_hu: 0}
    stenoses:
      - {vessel: D1, at: 0.7, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
  - name: plaque_45
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    plaque: {noncalcified_hu: 45}
    stenoses:
      - {vessel: D1, at: 0.7, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
  - name: plaque_80
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    plaque: {noncalcified_hu: 80}
    stenoses:
      - {vessel: D1, at: 0.7, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
  - name: plaque_120
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    plaque: {noncalcified_hu: 120}
    stenoses:
      - {vessel: D1, at: 0.7, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: noncalcified}
