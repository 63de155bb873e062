# diag16: sixteen CCTA-like datasets drawn at random (Python random, seed 11) on 2026-12-17
# (fifth session) to look for structural failures outside test9 and diag12: contrast
# 330-520 HU, in-plane voxels 0.30-0.45 mm, slices 0.40-0.60 mm, noise 18-40 HU (correlated
# 0.3-0.6 mm), PSF 0.3-0.5 mm, one or two stenoses 50-90 % of every plaque type anywhere
# along the main vessels, and calcium nodules that narrow nothing. Not used to choose a
# parameter:
#   stenomap bench lesions --suite experiments/phantoms/diag16.yaml -v
# (sixth session: diag16_14's D1 stenosis, drawn at 0.19, lay inside the LAD's lumen; at 0.41
# it starts at the ostium, since the generator refuses a stenosis centred inside another lumen)
datasets:
  - name: diag16_01
    template: left_coronary
    contrast_hu: 470
    spacing: [0.43, 0.43, 0.57]
    imaging: {noise_hu: 32, noise_correlation_mm: 0.5, blur_mm: 0.42}
    stenoses:
      - {vessel: D1, at: 0.48, obstruction: 0.6, length_mm: 8, plaque: noncalcified, eccentricity: 0.3, angle_deg: 120}
    calcium_nodules:
      - {vessel: D1, at: 0.69, diameter_mm: 1.6, angle_deg: 0}
  - name: diag16_02
    template: right_coronary
    contrast_hu: 520
    spacing: [0.45, 0.45, 0.59]
    imaging: {noise_hu: 38, noise_correlation_mm: 0.3, blur_mm: 0.30}
    stenoses:
      - {vessel: RCA, at: 0.19, obstruction: 0.6, length_mm: 4, plaque: calcified, eccentricity: 0.0, angle_deg: 210}
      - {vessel: RCA, at: 0.46, obstruction: 0.9, length_mm: 4, plaque: noncalcified, eccentricity: 0.6, angle_deg: 120}
    calcium_nodules:
      - {vessel: RCA, at: 0.47, diameter_mm: 1.2, angle_deg: 240}
  - name: diag16_03
    template: left_coronary
    contrast_hu: 400
    spacing: [0.41, 0.41, 0.46]
    imaging: {noise_hu: 34, noise_correlation_mm: 0.4, blur_mm: 0.31}
    stenoses:
      - {vessel: LCX, at: 0.23, obstruction: 0.8, length_mm: 5, plaque: noncalcified, eccentricity: 0.0, angle_deg: 300}
    calcium_nodules:
      - {vessel: LAD, at: 0.76, diameter_mm: 1.0, angle_deg: 180}
  - name: diag16_04
    template: right_coronary
    contrast_hu: 390
    spacing: [0.36, 0.36, 0.41]
    imaging: {noise_hu: 39, noise_correlation_mm: 0.4, blur_mm: 0.32}
    stenoses:
      - {vessel: RCA, at: 0.82, obstruction: 0.6, length_mm: 3, plaque: noncalcified, eccentricity: 0.6, angle_deg: 30}
      - {vessel: RCA, at: 0.19, obstruction: 0.6, length_mm: 6, plaque: calcified, eccentricity: 0.6, angle_deg: 90}
    calcium_nodules:
      - {vessel: RCA, at: 0.79, diameter_mm: 1.6, angle_deg: 180}
  - name: diag16_05
    template: right_coronary
    contrast_hu: 390
    spacing: [0.36, 0.36, 0.48]
    imaging: {noise_hu: 18, noise_correlation_mm: 0.4, blur_mm: 0.49}
    stenoses:
      - {vessel: RCA, at: 0.85, obstruction: 0.6, length_mm: 3, plaque: noncalcified, eccentricity: 0.3, angle_deg: 270}
      - {vessel: RCA, at: 0.18, obstruction: 0.6, length_mm: 4, plaque: mixed, eccentricity: 0.3, angle_deg: 0}
  - name: diag16_06
    template: left_coronary
    contrast_hu: 350
    spacing: [0.42, 0.42, 0.48]
    imaging: {noise_hu: 20, noise_correlation_mm: 0.4, blur_mm: 0.43}
    stenoses:
      - {vessel: D1, at: 0.41, obstruction: 0.8, length_mm: 8, plaque: noncalcified, eccentricity: 0.6, angle_deg: 210}
  - name: diag16_07
    template: left_coronary
    contrast_hu: 370
    spacing: [0.43, 0.43, 0.44]
    imaging: {noise_hu: 27, noise_correlation_mm: 0.6, blur_mm: 0.46}
    stenoses:
      - {vessel: D1, at: 0.28, obstruction: 0.6, length_mm: 8, plaque: calcified, eccentricity: 0.3, angle_deg: 210}
  - name: diag16_08
    template: left_coronary
    contrast_hu: 490
    spacing: [0.31, 0.31, 0.42]
    imaging: {noise_hu: 26, noise_correlation_mm: 0.4, blur_mm: 0.44}
    stenoses:
      - {vessel: LCX, at: 0.73, obstruction: 0.8, length_mm: 8, plaque: mixed, eccentricity: 0.6, angle_deg: 60}
      - {vessel: D1, at: 0.83, obstruction: 0.6, length_mm: 4, plaque: mixed, eccentricity: 0.6, angle_deg: 300}
  - name: diag16_09
    template: right_coronary
    contrast_hu: 390
    spacing: [0.31, 0.31, 0.44]
    imaging: {noise_hu: 18, noise_correlation_mm: 0.3, blur_mm: 0.38}
    stenoses:
      - {vessel: RCA, at: 0.18, obstruction: 0.7, length_mm: 5, plaque: calcified, eccentricity: 0.6, angle_deg: 60}
    calcium_nodules:
      - {vessel: RCA, at: 0.73, diameter_mm: 1.8, angle_deg: 300}
  - name: diag16_10
    template: right_coronary
    contrast_hu: 370
    spacing: [0.40, 0.40, 0.52]
    imaging: {noise_hu: 36, noise_correlation_mm: 0.3, blur_mm: 0.30}
    stenoses:
      - {vessel: RCA, at: 0.82, obstruction: 0.9, length_mm: 3, plaque: calcified, eccentricity: 0.0, angle_deg: 210}
    calcium_nodules:
      - {vessel: RCA, at: 0.25, diameter_mm: 1.4, angle_deg: 330}
  - name: diag16_11
    template: left_coronary
    contrast_hu: 370
    spacing: [0.44, 0.44, 0.55]
    imaging: {noise_hu: 28, noise_correlation_mm: 0.4, blur_mm: 0.44}
    stenoses:
      - {vessel: LCX, at: 0.81, obstruction: 0.8, length_mm: 3, plaque: calcified, eccentricity: 0.0, angle_deg: 270}
  - name: diag16_12
    template: left_coronary
    contrast_hu: 350
    spacing: [0.39, 0.39, 0.52]
    imaging: {noise_hu: 20, noise_correlation_mm: 0.5, blur_mm: 0.50}
    stenoses:
      - {vessel: D1, at: 0.38, obstruction: 0.8, length_mm: 8, plaque: mixed, eccentricity: 0.3, angle_deg: 240}
      - {vessel: LAD, at: 0.51, obstruction: 0.5, length_mm: 8, plaque: mixed, eccentricity: 0.6, angle_deg: 30}
    calcium_nodules:
      - {vessel: LAD, at: 0.77, diameter_mm: 1.1, angle_deg: 270}
  - name: diag16_13
    template: right_coronary
    contrast_hu: 330
    spacing: [0.44, 0.44, 0.45]
    imaging: {noise_hu: 29, noise_correlation_mm: 0.4, blur_mm: 0.44}
    stenoses:
      - {vessel: RCA, at: 0.68, obstruction: 0.8, length_mm: 5, plaque: mixed, eccentricity: 0.0, angle_deg: 150}
    calcium_nodules:
      - {vessel: RCA, at: 0.32, diameter_mm: 1.3, angle_deg: 90}
  - name: diag16_14
    template: left_coronary
    contrast_hu: 430
    spacing: [0.36, 0.36, 0.52]
    imaging: {noise_hu: 24, noise_correlation_mm: 0.3, blur_mm: 0.40}
    stenoses:
      - {vessel: D1, at: 0.41, obstruction: 0.6, length_mm: 5, plaque: noncalcified, eccentricity: 0.3, angle_deg: 210}
    calcium_nodules:
      - {vessel: LAD, at: 0.70, diameter_mm: 1.3, angle_deg: 240}
  - name: diag16_15
    template: left_coronary
    contrast_hu: 520
    spacing: [0.40, 0.40, 0.54]
    imaging: {noise_hu: 32, noise_correlation_mm: 0.4, blur_mm: 0.47}
    stenoses:
      - {vessel: D1, at: 0.18, obstruction: 0.9, length_mm: 5, plaque: mixed, eccentricity: 0.3, angle_deg: 300}
    calcium_nodules:
      - {vessel: LCX, at: 0.31, diameter_mm: 1.6, angle_deg: 120}
  - name: diag16_16
    template: left_coronary
    contrast_hu: 360
    spacing: [0.42, 0.42, 0.56]
    imaging: {noise_hu: 32, noise_correlation_mm: 0.3, blur_mm: 0.41}
    stenoses:
      - {vessel: LCX, at: 0.82, obstruction: 0.6, length_mm: 4, plaque: mixed, eccentricity: 0.3, angle_deg: 60}
      - {vessel: D1, at: 0.40, obstruction: 0.9, length_mm: 6, plaque: calcified, eccentricity: 0.0, angle_deg: 60}
    calcium_nodules:
      - {vessel: LCX, at: 0.52, diameter_mm: 1.8, angle_deg: 240}
