# diag12: twelve CCTA-like datasets made at random (seed 7) from the templates after the
# calcium-section pass was built, to look for failure modes outside test9: stenoses at
# 0.3 and 0.7 of the LAD, LCX and RCA (some where a side branch leaves), every plaque
# type, eccentricities 0-0.6, contrast 360-480 HU, PSF 0.35-0.5 mm, noise 20-30 HU.
# Not used to choose a parameter (docs/lumen-profile.md, "Known limits"):
#   stenomap bench lesions --suite experiments/phantoms/diag12.yaml -v
datasets:
  - name: diag_01
    template: left_coronary
    contrast_hu: 360
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 180}
      - {vessel: LCX, at: 0.7, obstruction: 0.5, length_mm: 4, plaque: noncalcified, eccentricity: 0, angle_deg: 0}
  - name: diag_02
    template: right_coronary
    contrast_hu: 400
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 20, blur_mm: 0.5}
    stenoses:
      - {vessel: RCA, at: 0.3, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0.3, angle_deg: 0}
      - {vessel: RCA, at: 0.7, obstruction: 0.5, length_mm: 6, plaque: mixed, eccentricity: 0.6, angle_deg: 0}
  - name: diag_03
    template: left_coronary
    contrast_hu: 360
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 20, blur_mm: 0.35}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 6, plaque: calcified, eccentricity: 0.3, angle_deg: 90}
      - {vessel: LCX, at: 0.7, obstruction: 0.5, length_mm: 4, plaque: noncalcified, eccentricity: 0.3, angle_deg: 90}
  - name: diag_04
    template: left_coronary
    contrast_hu: 360
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 20, blur_mm: 0.45}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0, angle_deg: 270}
      - {vessel: LCX, at: 0.7, obstruction: 0.8, length_mm: 5, plaque: calcified, eccentricity: 0.3, angle_deg: 270}
  - name: diag_05
    template: left_coronary
    contrast_hu: 400
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 20, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.5, length_mm: 5, plaque: noncalcified, eccentricity: 0.3, angle_deg: 270}
      - {vessel: LCX, at: 0.7, obstruction: 0.8, length_mm: 4, plaque: calcified, eccentricity: 0.6, angle_deg: 0}
  - name: diag_06
    template: right_coronary
    contrast_hu: 400
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: RCA, at: 0.3, obstruction: 0.8, length_mm: 6, plaque: mixed, eccentricity: 0, angle_deg: 0}
      - {vessel: RCA, at: 0.7, obstruction: 0.7, length_mm: 6, plaque: calcified, eccentricity: 0.6, angle_deg: 180}
  - name: diag_07
    template: left_coronary
    contrast_hu: 360
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 20, blur_mm: 0.5}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.7, length_mm: 4, plaque: mixed, eccentricity: 0.6, angle_deg: 0}
      - {vessel: LCX, at: 0.7, obstruction: 0.7, length_mm: 5, plaque: noncalcified, eccentricity: 0.6, angle_deg: 270}
  - name: diag_08
    template: right_coronary
    contrast_hu: 480
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 20, blur_mm: 0.45}
    stenoses:
      - {vessel: RCA, at: 0.3, obstruction: 0.7, length_mm: 5, plaque: mixed, eccentricity: 0.6, angle_deg: 0}
      - {vessel: RCA, at: 0.7, obstruction: 0.5, length_mm: 6, plaque: mixed, eccentricity: 0.3, angle_deg: 90}
  - name: diag_09
    template: left_coronary
    contrast_hu: 480
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.5}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.5, length_mm: 6, plaque: mixed, eccentricity: 0.3, angle_deg: 270}
      - {vessel: LCX, at: 0.7, obstruction: 0.7, length_mm: 6, plaque: mixed, eccentricity: 0.3, angle_deg: 180}
  - name: diag_10
    template: left_coronary
    contrast_hu: 480
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 30, blur_mm: 0.45}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 4, plaque: mixed, eccentricity: 0, angle_deg: 90}
      - {vessel: LCX, at: 0.7, obstruction: 0.6, length_mm: 6, plaque: mixed, eccentricity: 0, angle_deg: 270}
  - name: diag_11
    template: left_coronary
    contrast_hu: 360
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.45}
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 6, plaque: mixed, eccentricity: 0.6, angle_deg: 180}
      - {vessel: LCX, at: 0.7, obstruction: 0.7, length_mm: 5, plaque: mixed, eccentricity: 0.6, angle_deg: 0}
  - name: diag_12
    template: right_coronary
    contrast_hu: 480
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.5}
    stenoses:
      - {vessel: RCA, at: 0.3, obstruction: 0.5, length_mm: 4, plaque: mixed, eccentricity: 0.6, angle_deg: 270}
      - {vessel: RCA, at: 0.7, obstruction: 0.6, length_mm: 4, plaque: calcified, eccentricity: 0, angle_deg: 270}
