# noise_free_lad4: diag_01's LAD lesion (50 % non-calcified, 6 mm, concentric; contrast
# 360 HU, 0.38 x 0.38 x 0.45 mm voxels) with almost no noise (0.5 HU): at the D1 origin
# (0.3 of the LAD), mid-LAD (0.45) with a 0.4 mm and a 0.1 mm PSF, and a flat profile.
# Made on 2026-12-17 (fifth session) to separate the rays' own bias from noise and the
# junction (docs/lumen-profile.md, "How the parameters were chosen"); no parameter was
# chosen on it:
#   stenomap bench lesions --suite experiments/phantoms/noise_free_lad4.yaml -v
datasets:
  - name: j_junc
    template: left_coronary
    contrast_hu: 360
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 0.5, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: j_mid
    template: left_coronary
    contrast_hu: 360
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 0.5, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.45, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: j_sharp
    template: left_coronary
    contrast_hu: 360
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 0.5, blur_mm: 0.1}
    stenoses:
      - {vessel: LAD, at: 0.45, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: j_mid_flat
    template: left_coronary
    contrast_hu: 360
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 0.5, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.45, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180, profile: flat}
