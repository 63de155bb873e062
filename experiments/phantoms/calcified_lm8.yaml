# calcified_lm8: eight CCTA-like datasets, each with one calcified stenosis of the left main
# (LM) near the aortic root, over the range issue 13 names (2026-12-18, fourteenth session):
# contrast 320-520 HU, voxels 0.35-0.45 mm in-plane and 0.40-0.50 mm between slices,
# correlated noise 18-40 HU, PSF 0.35-0.5 mm, calcium 450-1200 HU, obstruction 50-70 %,
# eccentricity 0-0.6, 3-7 mm long. Written before it was run; a diagnostic like ostial8, not
# used to choose a parameter:
#   stenomap bench lesions --suite experiments/phantoms/calcified_lm8.yaml -v
datasets:
  - name: calcified_lm8_01
    template: left_coronary
    contrast_hu: 340
    spacing: [0.40, 0.40, 0.50]
    imaging: {noise_hu: 30, noise_correlation_mm: 0.5, blur_mm: 0.45}
    stenoses:
      - {vessel: LM, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: calcified, eccentricity: 0.3, angle_deg: 0}
  - name: calcified_lm8_02
    template: left_coronary
    contrast_hu: 480
    spacing: [0.35, 0.35, 0.40]
    imaging: {noise_hu: 20, noise_correlation_mm: 0.3, blur_mm: 0.35}
    stenoses:
      - {vessel: LM, at: 0.4, obstruction: 0.5, length_mm: 4, plaque: calcified, eccentricity: 0.6, angle_deg: 180}
  - name: calcified_lm8_03
    template: left_coronary
    contrast_hu: 420
    spacing: [0.45, 0.45, 0.50]
    imaging: {noise_hu: 35, noise_correlation_mm: 0.4, blur_mm: 0.45}
    stenoses:
      - {vessel: LM, at: 0.6, obstruction: 0.6, length_mm: 6, plaque: calcified, eccentricity: 0.0, angle_deg: 0}
  - name: calcified_lm8_04
    template: left_coronary
    contrast_hu: 380
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, noise_correlation_mm: 0.4, blur_mm: 0.4}
    plaque: {calcium_hu: 1200}
    stenoses:
      - {vessel: LM, at: 0.5, obstruction: 0.5, length_mm: 3, plaque: calcified, eccentricity: 0.5, angle_deg: 270}
  - name: calcified_lm8_05
    template: left_coronary
    contrast_hu: 520
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 40, noise_correlation_mm: 0.6, blur_mm: 0.5}
    stenoses:
      - {vessel: LM, at: 0.35, obstruction: 0.55, length_mm: 5, plaque: calcified, eccentricity: 0.3, angle_deg: 120}
  - name: calcified_lm8_06
    template: left_coronary
    contrast_hu: 320
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 18, noise_correlation_mm: 0.3, blur_mm: 0.4}
    plaque: {calcium_hu: 450}
    stenoses:
      - {vessel: LM, at: 0.55, obstruction: 0.7, length_mm: 5, plaque: calcified, eccentricity: 0.4, angle_deg: 60}
  - name: calcified_lm8_07
    template: left_coronary
    contrast_hu: 450
    spacing: [0.40, 0.40, 0.45]
    imaging: {noise_hu: 28, noise_correlation_mm: 0.5, blur_mm: 0.42}
    stenoses:
      - {vessel: LM, at: 0.45, obstruction: 0.5, length_mm: 7, plaque: calcified, eccentricity: 0.6, angle_deg: 300}
  - name: calcified_lm8_08
    template: left_coronary
    contrast_hu: 400
    spacing: [0.36, 0.36, 0.42]
    imaging: {noise_hu: 22, noise_correlation_mm: 0.4, blur_mm: 0.38}
    plaque: {calcium_hu: 900}
    stenoses:
      - {vessel: LM, at: 0.5, obstruction: 0.6, length_mm: 4, plaque: calcified, eccentricity: 0.0, angle_deg: 0}
