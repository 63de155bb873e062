# challenge18: eighteen CCTA-like datasets with per-segment reference grades, for sensitivity/PPV like Table 3.4
# Segments with < 50 % and >= 50 % stenoses and two occlusions (100 %, flat profile);
# each dataset's JSON gives every segment's reference grade (the largest stenosis in it).
# Aortic enhancement varies from 340 to 520 HU between scans.
datasets:
  - name: challenge18_01
    template: left_coronary
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.5, obstruction: 0.6, length_mm: 5, plaque: noncalcified, eccentricity: 0.3}
      - {vessel: LCX, segment: 13, at: 0.5, obstruction: 0.3, length_mm: 4, plaque: calcified, eccentricity: 0.6}
  - name: challenge18_02
    template: left_coronary
    contrast_hu: 360
    spacing: [0.33, 0.33, 0.45]
    imaging: {noise_hu: 22, blur_mm: 0.35}
    stenoses:
      - {vessel: LM, at: 0.5, obstruction: 0.4, length_mm: 4, plaque: calcified, eccentricity: 0.5}
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.75, length_mm: 6, plaque: mixed, eccentricity: 0.4}
  - name: challenge18_03
    template: right_coronary
    spacing: [0.36, 0.36, 0.45]
    imaging: {noise_hu: 28, blur_mm: 0.45}
    stenoses:
      - {vessel: RCA, segment: 1, at: 0.6, obstruction: 1.0, length_mm: 8, plaque: noncalcified, profile: flat}
      - {vessel: RCA, segment: 3, at: 0.5, obstruction: 0.3, length_mm: 4, plaque: mixed, eccentricity: 0.5}
  - name: challenge18_04
    template: left_coronary
    spacing: [0.38, 0.38, 0.45]
    imaging: {noise_hu: 24, blur_mm: 0.4}
    stenoses:
      - {vessel: LCX, segment: 11, at: 0.5, obstruction: 0.55, length_mm: 5, plaque: mixed, eccentricity: 0.5}
      - {vessel: D1, at: 0.4, obstruction: 0.2, length_mm: 4, plaque: noncalcified}
  - name: challenge18_05
    template: left_coronary
    contrast_hu: 500
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 26, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.4, obstruction: 0.45, length_mm: 4, plaque: calcified, eccentricity: 0.6}
      - {vessel: LAD, segment: 8, at: 0.35, obstruction: 0.65, length_mm: 5, plaque: noncalcified, eccentricity: 0.2, profile: gaussian}
  - name: challenge18_06
    template: right_coronary
    spacing: [0.32, 0.32, 0.45]
    imaging: {noise_hu: 20, blur_mm: 0.35}
    stenoses:
      - {vessel: RCA, segment: 2, at: 0.5, obstruction: 0.85, length_mm: 6, plaque: calcified, eccentricity: 0.4}
  - name: challenge18_07
    template: left_coronary
    spacing: [0.40, 0.40, 0.45]
    imaging: {noise_hu: 30, blur_mm: 0.5}
    stenoses:
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 1.0, length_mm: 10, plaque: noncalcified, profile: flat}
  - name: challenge18_08
    template: right_coronary
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: RCA, segment: 1, at: 0.5, obstruction: 0.35, length_mm: 4, plaque: noncalcified, eccentricity: 0.3}
      - {vessel: RCA, segment: 2, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: mixed, eccentricity: 0.5}
  - name: challenge18_09
    template: left_coronary
    contrast_hu: 340
    spacing: [0.34, 0.34, 0.45]
    imaging: {noise_hu: 23, blur_mm: 0.4}
    stenoses:
      - {vessel: LCX, segment: 13, at: 0.5, obstruction: 0.9, length_mm: 5, plaque: noncalcified, eccentricity: 0.2}
  - name: challenge18_10
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    imaging: {noise_hu: 27, blur_mm: 0.45}
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.5, obstruction: 0.25, length_mm: 4, plaque: noncalcified}
      - {vessel: LCX, segment: 11, at: 0.5, obstruction: 0.4, length_mm: 4, plaque: calcified, eccentricity: 0.6}
  - name: challenge18_11
    template: right_coronary
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 29, blur_mm: 0.5}
    stenoses:
      - {vessel: RCA, segment: 3, at: 0.5, obstruction: 0.7, length_mm: 6, plaque: mixed, eccentricity: 0.4}
  - name: challenge18_12
    template: left_coronary
    contrast_hu: 460
    spacing: [0.31, 0.31, 0.45]
    imaging: {noise_hu: 21, blur_mm: 0.35}
    stenoses:
      - {vessel: LM, at: 0.5, obstruction: 0.55, length_mm: 4, plaque: calcified, eccentricity: 0.5}
  - name: challenge18_13
    template: left_coronary
    spacing: [0.37, 0.37, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: D1, at: 0.4, obstruction: 0.6, length_mm: 4, plaque: noncalcified, eccentricity: 0.3}
      - {vessel: LAD, segment: 7, at: 0.6, obstruction: 0.3, length_mm: 4, plaque: calcified, eccentricity: 0.5}
  - name: challenge18_14
    template: right_coronary
    contrast_hu: 380
    spacing: [0.34, 0.34, 0.45]
    imaging: {noise_hu: 26, blur_mm: 0.45}
    stenoses:
      - {vessel: RCA, segment: 2, at: 0.4, obstruction: 0.45, length_mm: 5, plaque: calcified, eccentricity: 0.6}
      - {vessel: RCA, segment: 3, at: 0.5, obstruction: 0.8, length_mm: 6, plaque: noncalcified, eccentricity: 0.2}
  - name: challenge18_15
    template: left_coronary
    spacing: [0.35, 0.35, 0.45]
    imaging: {noise_hu: 24, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.5, obstruction: 0.95, length_mm: 5, plaque: mixed, eccentricity: 0.3}
  - name: challenge18_16
    template: left_coronary
    spacing: [0.39, 0.39, 0.45]
    imaging: {noise_hu: 28, blur_mm: 0.45}
    stenoses:
      - {vessel: LAD, segment: 8, at: 0.3, obstruction: 0.5, length_mm: 4, plaque: calcified, eccentricity: 0.5}
      - {vessel: LCX, segment: 13, at: 0.4, obstruction: 0.2, length_mm: 4, plaque: noncalcified}
  - name: challenge18_17
    template: right_coronary
    contrast_hu: 520
    spacing: [0.33, 0.33, 0.45]
    imaging: {noise_hu: 22, blur_mm: 0.35}
    stenoses:
      - {vessel: RCA, segment: 1, at: 0.5, obstruction: 0.3, length_mm: 4, plaque: calcified, eccentricity: 0.6}
  - name: challenge18_18
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    imaging: {noise_hu: 25, blur_mm: 0.4}
    stenoses:
      - {vessel: LAD, segment: 7, at: 0.4, obstruction: 0.65, length_mm: 5, plaque: mixed, eccentricity: 0.4}
      - {vessel: LCX, segment: 11, at: 0.5, obstruction: 0.75, length_mm: 5, plaque: noncalcified, eccentricity: 0.3}
