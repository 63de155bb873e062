# One right-coronary phantom at test9_08's contrast (340 HU), voxels (0.4 x 0.4 x 0.45 mm)
# and PSF (0.4 mm), with 12 HU of noise: enough for the myocardium's noise to cross the
# lumen threshold in fragments (healthy_calibration.py).
datasets:
  - name: rca_noise12
    template: right_coronary
    contrast_hu: 340
    spacing: [0.40, 0.40, 0.45]
    imaging: {noise_hu: 12, blur_mm: 0.4}
    stenoses:
      - {vessel: RCA, segment: 2, at: 0.3, obstruction: 0.7, length_mm: 5, plaque: calcified}
