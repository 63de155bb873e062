# variety12: twelve held-out CCTA-like datasets with what real scans have and test9 lacks: calcified nodules that narrow nothing (blooming), diffuse lesions up to 10 mm, ostial and bifurcation lesions, strongly correlated noise, low and high contrast, voxels 0.35-0.45 mm in-plane and 0.40-0.50 mm between slices
# (2026-12-17, sixth session: the ostial lesions of variety12_04 (D1) and variety12_07 (RCA) lay
# inside the LAD's and the aorta's lumen, where the scan showed no narrowing; they now start at
# the ostium, and the generator refuses a stenosis centred inside another lumen)
# Never used to choose a parameter: `stenomap bench lesions --suite variety12` reports it.
datasets:
  - name: variety12_01  # calcium nodules that narrow nothing, no stenosis
    template: left_coronary
    spacing: [0.35, 0.35, 0.45]
    calcium_nodules:
      - {vessel: LAD, segment: 6, at: 0.5, diameter_mm: 1.5, angle_deg: 90}
      - {vessel: LCX, segment: 11, at: 0.6, diameter_mm: 1.2, angle_deg: 200}
      - {vessel: LAD, segment: 7, at: 0.5, diameter_mm: 1.8, angle_deg: 0}
  - name: variety12_02  # diffuse 10 mm LAD lesion, nodule on the RCA view's LAD
    template: left_coronary
    spacing: [0.40, 0.40, 0.50]
    imaging: {noise_hu: 35, noise_correlation_mm: 0.6, blur_mm: 0.45}
    stenoses:
      - {vessel: LAD, segment: 7, at: 0.5, obstruction: 0.6, length_mm: 10, plaque: noncalcified, profile: flat}
    calcium_nodules:
      - {vessel: LCX, segment: 13, at: 0.4, diameter_mm: 1.4, angle_deg: 45}
  - name: variety12_03  # ostial LAD 70 %, low contrast
    template: left_coronary
    contrast_hu: 320
    spacing: [0.38, 0.38, 0.45]
    stenoses:
      - {vessel: LAD, segment: 6, at: 0.2, obstruction: 0.7, length_mm: 4, plaque: noncalcified}
  - name: variety12_04  # bifurcation: ostial D1 60 % and LAD 50 % at the D1 origin
    template: left_coronary
    spacing: [0.36, 0.36, 0.42]
    stenoses:
      - {vessel: D1, at: 0.28, obstruction: 0.6, length_mm: 3, plaque: noncalcified}
      - {vessel: LAD, segment: 6, at: 0.9, obstruction: 0.5, length_mm: 5, plaque: mixed, eccentricity: 0.5}
  - name: variety12_05  # eccentric 80 % calcified, strongly correlated noise
    template: right_coronary
    spacing: [0.42, 0.42, 0.48]
    imaging: {noise_hu: 40, noise_correlation_mm: 0.6, blur_mm: 0.5}
    stenoses:
      - {vessel: RCA, segment: 2, at: 0.5, obstruction: 0.8, length_mm: 5, plaque: calcified, eccentricity: 0.8, angle_deg: 120}
  - name: variety12_06  # diffuse 8 mm 50 % mixed RCA, two nodules, high contrast
    template: right_coronary
    contrast_hu: 520
    spacing: [0.35, 0.35, 0.40]
    imaging: {noise_hu: 18}
    stenoses:
      - {vessel: RCA, segment: 3, at: 0.5, obstruction: 0.5, length_mm: 8, plaque: mixed}
    calcium_nodules:
      - {vessel: RCA, segment: 1, at: 0.5, diameter_mm: 1.6, angle_deg: 30}
      - {vessel: RCA, segment: 2, at: 0.3, diameter_mm: 1.2, angle_deg: 250}
  - name: variety12_07  # ostial RCA 75 %, 40 % distractor
    template: right_coronary
    spacing: [0.45, 0.45, 0.50]
    stenoses:
      - {vessel: RCA, segment: 1, at: 0.31, obstruction: 0.75, length_mm: 4, plaque: noncalcified}
      - {vessel: RCA, segment: 3, at: 0.6, obstruction: 0.4, length_mm: 5, plaque: noncalcified}
  - name: variety12_08  # short 2 mm 70 % lesion, 0.45 mm voxels
    template: left_coronary
    spacing: [0.45, 0.45, 0.50]
    imaging: {noise_hu: 30, blur_mm: 0.5}
    stenoses:
      - {vessel: LCX, segment: 11, at: 0.5, obstruction: 0.7, length_mm: 2, plaque: noncalcified}
  - name: variety12_09  # eccentric 60 % non-calcified near a nodule on another segment
    template: left_coronary
    contrast_hu: 400
    spacing: [0.37, 0.37, 0.45]
    imaging: {noise_hu: 26, noise_correlation_mm: 0.5}
    stenoses:
      - {vessel: LAD, segment: 7, at: 0.4, obstruction: 0.6, length_mm: 5, plaque: noncalcified, eccentricity: 0.9, angle_deg: 200}
    calcium_nodules:
      - {vessel: LAD, segment: 6, at: 0.4, diameter_mm: 1.7, angle_deg: 100}
  - name: variety12_10  # occlusion of the mid LAD, 30 % distractor
    template: left_coronary
    spacing: [0.39, 0.39, 0.45]
    stenoses:
      - {vessel: LAD, segment: 7, at: 0.4, obstruction: 1.0, length_mm: 6, plaque: noncalcified, profile: flat}
      - {vessel: LCX, segment: 11, at: 0.5, obstruction: 0.3, length_mm: 4, plaque: mixed}
  - name: variety12_11  # OM1 55 % and distal LCX 65 % calcified, low contrast, anisotropic voxels
    template: left_coronary
    contrast_hu: 300
    spacing: [0.36, 0.36, 0.50]
    imaging: {noise_hu: 24, noise_correlation_mm: 0.4}
    stenoses:
      - {vessel: OM1, at: 0.4, obstruction: 0.55, length_mm: 4, plaque: noncalcified}
      - {vessel: LCX, segment: 13, at: 0.5, obstruction: 0.65, length_mm: 5, plaque: calcified, eccentricity: 0.3}
  - name: variety12_12  # healthy right coronary with nodules only
    template: right_coronary
    spacing: [0.40, 0.40, 0.45]
    calcium_nodules:
      - {vessel: RCA, segment: 2, at: 0.6, diameter_mm: 2.0, angle_deg: 0}
      - {vessel: RCA, segment: 3, at: 0.4, diameter_mm: 1.3, angle_deg: 180}
