# eval10: ten CCTA-like datasets like Table 3.3, one per row (locations, grades, plaque types)
# Pixel size 0.30-0.42 mm and 0.45 mm slices as in §3.6.1; aortic enhancement 350-480 HU.
# A few < 50 % stenoses are added as distractors; they are in the JSON with label 0.
datasets:
  - name: eval10_01  # proximal LAD 80 %, non-calcified and calcified plaques
    template: left_coronary
    spacing: [0.35, 0.35, 0.45]
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.3, obstruction: 0.8, length_mm: 4, plaque: noncalcified}
      - {vessel: LAD, segment: 6, at: 0.78, obstruction: 0.8, length_mm: 4, plaque: calcified, eccentricity: 0.5}
  - name: eval10_02  # LM, proximal LAD, proximal LCX 50 %, calcified plaque
    template: left_coronary
    spacing: [0.32, 0.32, 0.45]
    stenoses:
      - {vessel: LM, at: 0.5, obstruction: 0.5, length_mm: 4, plaque: calcified, eccentricity: 0.5}
      - {vessel: LAD, segment: 6, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: calcified}
      - {vessel: LCX, segment: 11, at: 0.5, obstruction: 0.5, length_mm: 5, plaque: calcified, eccentricity: 0.4}
  - name: eval10_03  # proximal LAD 70 %, calcified plaque
    template: left_coronary
    contrast_hu: 380
    spacing: [0.38, 0.38, 0.45]
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.55, obstruction: 0.7, length_mm: 5, plaque: calcified, eccentricity: 0.6}
      - {vessel: LCX, segment: 13, at: 0.5, obstruction: 0.3, length_mm: 4, plaque: noncalcified}
  - name: eval10_04  # LM, proximal LAD 70 %, calcified plaque
    template: left_coronary
    spacing: [0.36, 0.36, 0.45]
    stenoses:
      - {vessel: LM, at: 0.55, obstruction: 0.7, length_mm: 4, plaque: calcified}
      - {vessel: LAD, segment: 6, at: 0.6, obstruction: 0.7, length_mm: 5, plaque: calcified, eccentricity: 0.5}
  - name: eval10_05  # proximal LAD 80 %, mixed plaque
    template: left_coronary
    spacing: [0.34, 0.34, 0.45]
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.5, obstruction: 0.8, length_mm: 6, plaque: mixed, eccentricity: 0.4}
  - name: eval10_06  # proximal LAD 80 %, mixed plaque
    template: left_coronary
    contrast_hu: 480
    spacing: [0.42, 0.42, 0.45]
    imaging: {noise_hu: 30, blur_mm: 0.5}
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.4, obstruction: 0.8, length_mm: 5, plaque: mixed, profile: flat}
      - {vessel: D1, at: 0.5, obstruction: 0.35, length_mm: 4, plaque: noncalcified}
  - name: eval10_07  # mid LAD 70 %, mixed plaque
    template: left_coronary
    spacing: [0.30, 0.30, 0.45]
    imaging: {noise_hu: 22, blur_mm: 0.35}
    stenoses:
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.7, length_mm: 6, plaque: mixed, eccentricity: 0.5}
  - name: eval10_08  # proximal LAD 70 % calcified; distal LCX 70 % mixed
    template: left_coronary
    spacing: [0.35, 0.35, 0.45]
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.5, obstruction: 0.7, length_mm: 5, plaque: calcified}
      - {vessel: LCX, segment: 13, at: 0.45, obstruction: 0.7, length_mm: 5, plaque: mixed, eccentricity: 0.5}
  - name: eval10_09  # proximal to mid LAD 80 %, non-calcified plaque
    template: left_coronary
    contrast_hu: 350
    spacing: [0.37, 0.37, 0.45]
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.9, obstruction: 0.8, length_mm: 12, plaque: noncalcified, profile: flat, eccentricity: 0.3}
  - name: eval10_10  # proximal to mid LAD 90 %, calcified plaque
    template: left_coronary
    spacing: [0.33, 0.33, 0.45]
    imaging: {noise_hu: 27}
    stenoses:
      - {vessel: LAD, segment: 7, at: 0.15, obstruction: 0.9, length_mm: 10, plaque: calcified, eccentricity: 0.4}
      - {vessel: LCX, segment: 11, at: 0.6, obstruction: 0.4, length_mm: 4, plaque: mixed}
