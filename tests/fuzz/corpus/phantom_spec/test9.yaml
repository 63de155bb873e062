# test9: nine CCTA-like datasets for the parameter studies of §3.6.5 (window sizes, thresholds)
# Coronary diameters of 9-15 voxels proximally (Table 3.2 at 0.30-0.42 mm spacing),
# every plaque type, grades from 30 % to 90 %, noise 20-30 HU, PSF sigma 0.35-0.5 mm,
# aortic enhancement 340-500 HU.
datasets:
  - name: test9_01
    template: left_coronary
    spacing: [0.35, 0.35, 0.45]
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.5, obstruction: 0.7, length_mm: 5, plaque: noncalcified}
      - {vessel: LCX, segment: 13, at: 0.4, obstruction: 0.3, length_mm: 4, plaque: mixed}
  - name: test9_02
    template: left_coronary
    contrast_hu: 360
    spacing: [0.30, 0.30, 0.45]
    imaging: {noise_hu: 22, blur_mm: 0.35}
    stenoses:
      - {vessel: LM, at: 0.5, obstruction: 0.5, length_mm: 4, plaque: calcified, eccentricity: 0.6}
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.8, length_mm: 6, plaque: mixed, eccentricity: 0.3}
  - name: test9_03
    template: right_coronary
    spacing: [0.38, 0.38, 0.45]
    stenoses:
      - {vessel: RCA, segment: 1, at: 0.6, obstruction: 0.9, length_mm: 6, plaque: noncalcified}
      - {vessel: RCA, segment: 3, at: 0.4, obstruction: 0.4, length_mm: 5, plaque: calcified, eccentricity: 0.7}
  - name: test9_04
    template: left_coronary
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 30, blur_mm: 0.5}
    stenoses:
      - {vessel: LCX, segment: 11, at: 0.5, obstruction: 0.7, length_mm: 5, plaque: calcified}
      - {vessel: LAD, segment: 8, at: 0.3, obstruction: 0.5, length_mm: 4, plaque: noncalcified, profile: flat}
  - name: test9_05
    template: right_coronary
    contrast_hu: 500
    spacing: [0.33, 0.33, 0.45]
    imaging: {noise_hu: 20}
    stenoses:
      - {vessel: RCA, segment: 2, at: 0.5, obstruction: 0.6, length_mm: 7, plaque: mixed, eccentricity: 0.5, angle_deg: 90}
  - name: test9_06
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.3, obstruction: 0.9, length_mm: 4, plaque: calcified, eccentricity: 0.4}
      - {vessel: D1, at: 0.4, obstruction: 0.5, length_mm: 4, plaque: noncalcified}
      - {vessel: LAD, segment: 7, at: 0.7, obstruction: 0.3, length_mm: 5, plaque: noncalcified}
  - name: test9_07
    template: left_coronary
    spacing: [0.32, 0.32, 0.45]
    imaging: {noise_hu: 28, blur_mm: 0.45}
    stenoses:
      - {vessel: LCX, segment: 13, at: 0.5, obstruction: 0.8, length_mm: 6, plaque: noncalcified, profile: gaussian}
  - name: test9_08
    template: right_coronary
    contrast_hu: 340
    spacing: [0.40, 0.40, 0.45]
    stenoses:
      - {vessel: RCA, segment: 2, at: 0.3, obstruction: 0.7, length_mm: 5, plaque: calcified}
      - {vessel: RCA, segment: 3, at: 0.6, obstruction: 0.5, length_mm: 5, plaque: mixed}
  - name: test9_09
    template: left_coronary
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.8, obstruction: 0.6, length_mm: 5, plaque: mixed, eccentricity: 0.6}
      - {vessel: LCX, segment: 11, at: 0.4, obstruction: 0.4, length_mm: 4, plaque: calcified}
