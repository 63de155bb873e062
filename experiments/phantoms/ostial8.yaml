# ostial8: eight CCTA-like datasets with a stenosis of the left main (LM) or at the RCA's
# ostium, near the aorta, where a tree's root lies (2026-12-17, sixth session), to look at
# the detector's first millimetres of a tree: contrast 350-500 HU, voxels 0.33-0.45 mm,
# correlated noise 20-35 HU, PSF 0.35-0.45 mm, every plaque type. Written before it was
# run; a diagnostic like diag12 and diag16, not used to choose a parameter:
#   stenomap bench lesions --suite experiments/phantoms/ostial8.yaml -v
# (its first run showed three of them centred inside the aorta, where the scan showed no
# narrowing; the generator now refuses that, and ostial8_04, _05 and _08 start at the ostium)
datasets:
  - name: ostial8_01
    template: left_coronary
    contrast_hu: 450
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, noise_correlation_mm: 0.4, blur_mm: 0.4}
    stenoses:
      - {vessel: LM, at: 0.5, obstruction: 0.5, length_mm: 6, plaque: calcified, eccentricity: 0.3, angle_deg: 90}
  - name: ostial8_02
    template: left_coronary
    contrast_hu: 380
    spacing: [0.42, 0.42, 0.5]
    imaging: {noise_hu: 30, noise_correlation_mm: 0.5, blur_mm: 0.45}
    stenoses:
      - {vessel: LM, at: 0.35, obstruction: 0.6, length_mm: 5, plaque: noncalcified, eccentricity: 0.6, angle_deg: 200}
  - name: ostial8_03
    template: left_coronary
    contrast_hu: 500
    spacing: [0.33, 0.33, 0.4]
    imaging: {noise_hu: 20, noise_correlation_mm: 0.3, blur_mm: 0.35}
    stenoses:
      - {vessel: LM, at: 0.65, obstruction: 0.7, length_mm: 6, plaque: mixed, eccentricity: 0.3, angle_deg: 300}
  - name: ostial8_04
    template: left_coronary
    contrast_hu: 420
    spacing: [0.4, 0.4, 0.45]
    imaging: {noise_hu: 35, noise_correlation_mm: 0.4, blur_mm: 0.4}
    stenoses:
      - {vessel: LM, at: 0.41, obstruction: 0.7, length_mm: 4, plaque: calcified, eccentricity: 0.0, angle_deg: 0}
  - name: ostial8_05
    template: right_coronary
    contrast_hu: 470
    spacing: [0.36, 0.36, 0.45]
    imaging: {noise_hu: 25, noise_correlation_mm: 0.4, blur_mm: 0.4}
    stenoses:
      - {vessel: RCA, at: 0.12, obstruction: 0.7, length_mm: 5, plaque: noncalcified, eccentricity: 0.3, angle_deg: 120}
  - name: ostial8_06
    template: right_coronary
    contrast_hu: 360
    spacing: [0.45, 0.45, 0.5]
    imaging: {noise_hu: 28, noise_correlation_mm: 0.5, blur_mm: 0.45}
    stenoses:
      - {vessel: RCA, at: 0.08, obstruction: 0.6, length_mm: 6, plaque: calcified, eccentricity: 0.6, angle_deg: 30}
  - name: ostial8_07
    template: right_coronary
    contrast_hu: 430
    spacing: [0.35, 0.35, 0.42]
    imaging: {noise_hu: 22, noise_correlation_mm: 0.4, blur_mm: 0.38}
    stenoses:
      - {vessel: RCA, at: 0.1, obstruction: 0.8, length_mm: 4, plaque: mixed, eccentricity: 0.3, angle_deg: 240}
  - name: ostial8_08
    template: right_coronary
    contrast_hu: 400
    spacing: [0.4, 0.4, 0.45]
    imaging: {noise_hu: 30, noise_correlation_mm: 0.4, blur_mm: 0.42}
    stenoses:
      - {vessel: RCA, at: 0.12, obstruction: 0.5, length_mm: 6, plaque: noncalcified, eccentricity: 0.0, angle_deg: 0}
