# thin_plaque8: one 50 % non-calcified stenosis (6 mm, concentric) in the mid LAD at 0.45
# and 0.6 of its length (2.6-3 mm vessels, so 0.65-0.75 mm of plaque, thinner than the
# rays' 0.8 mm background search), at blood contrasts 330-550 HU, noise 25 HU, PSF 0.4 mm.
# Made on 2026-12-17 to measure how the plaque's share of the contrast, (P - B) / (L - B),
# pulls a moderate stenosis's degree down (docs/lumen-profile.md, "Known limits"). No
# parameter was chosen on it; its c330_045 showed a root traced in through the myocardium
# (now not measured: trim_tissue_ends):
#   stenomap bench lesions --suite experiments/phantoms/thin_plaque8.yaml -v
#   (and --set local_half_edge=false for the rays' lowest-point ends)
datasets:
  - name: c330_045
    template: left_coronary
    contrast_hu: 330
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.45, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: c330_06
    template: left_coronary
    contrast_hu: 330
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.6, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: c360_045
    template: left_coronary
    contrast_hu: 360
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.45, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: c360_06
    template: left_coronary
    contrast_hu: 360
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.6, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: c450_045
    template: left_coronary
    contrast_hu: 450
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.45, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: c450_06
    template: left_coronary
    contrast_hu: 450
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.6, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: c550_045
    template: left_coronary
    contrast_hu: 550
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.45, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
  - name: c550_06
    template: left_coronary
    contrast_hu: 550
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.6, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
