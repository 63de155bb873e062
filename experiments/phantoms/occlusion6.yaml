# occlusion6: six CCTA-like datasets with a total occlusion (100 %, flat profile) of 4-10 mm
# in the LAD, LCX or RCA (2026-12-17, sixth session), to look at how the detector bridges
# a cut in the lumen: contrast 360-500 HU, voxels 0.33-0.45 mm, correlated noise 20-35 HU,
# PSF 0.35-0.45 mm. Written before it was run; a diagnostic like diag12 and diag16, not
# used to choose a parameter:
#   stenomap bench lesions --suite experiments/phantoms/occlusion6.yaml -v
datasets:
  - name: occlusion6_01
    template: left_coronary
    contrast_hu: 450
    spacing: [0.36, 0.36, 0.45]
    imaging: {noise_hu: 25, noise_correlation_mm: 0.4, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, at: 0.45, obstruction: 1.0, length_mm: 6, plaque: noncalcified, profile: flat}
  - name: occlusion6_02
    template: left_coronary
    contrast_hu: 380
    spacing: [0.42, 0.42, 0.5]
    imaging: {noise_hu: 30, noise_correlation_mm: 0.5, blur_mm: 0.45}
    stenoses:
      - {vessel: LCX, at: 0.4, obstruction: 1.0, length_mm: 8, plaque: mixed, profile: flat}
  - name: occlusion6_03
    template: right_coronary
    contrast_hu: 500
    spacing: [0.33, 0.33, 0.4]
    imaging: {noise_hu: 20, noise_correlation_mm: 0.3, blur_mm: 0.35}
    stenoses:
      - {vessel: RCA, at: 0.35, obstruction: 1.0, length_mm: 10, plaque: noncalcified, profile: flat}
  - name: occlusion6_04
    template: right_coronary
    contrast_hu: 420
    spacing: [0.4, 0.4, 0.45]
    imaging: {noise_hu: 35, noise_correlation_mm: 0.4, blur_mm: 0.4}
    stenoses:
      - {vessel: RCA, at: 0.6, obstruction: 1.0, length_mm: 4, plaque: calcified, profile: flat}
  - name: occlusion6_05
    template: left_coronary
    contrast_hu: 470
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 25, noise_correlation_mm: 0.4, blur_mm: 0.42}
    stenoses:
      - {vessel: LAD, at: 0.7, obstruction: 1.0, length_mm: 5, plaque: noncalcified, profile: flat}
  - name: occlusion6_06
    template: left_coronary
    contrast_hu: 360
    spacing: [0.45, 0.45, 0.5]
    imaging: {noise_hu: 28, noise_correlation_mm: 0.5, blur_mm: 0.45}
    stenoses:
      - {vessel: LAD, at: 0.2, obstruction: 1.0, length_mm: 8, plaque: noncalcified, profile: flat}
