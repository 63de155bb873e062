# tortuous6: strongly tortuous vessels (amplitude 1.5-2.2 mm at wavelengths 9-14 mm:
# radii of curvature down to ~2-4 mm), healthy stretches and stenoses on bends; a
# diagnostic for the cross-sections' normal (tangent_mm), never used to choose it.
datasets:
  - name: tort_01
    size: [110, 110, 100]
    spacing: [0.38, 0.38, 0.45]
    origin: [0, 0, 0]
    background_hu: -100
    imaging: {noise_hu: 25, blur_mm: 0.4, noise_correlation_mm: 0.3}
    vessels:
      - name: LAD
        centreline: {type: tortuous, from: [20, 20, 3], to: [22, 22, 42], amplitude_mm: 1.5, wavelength_mm: 12}
        radius_mm: [1.6, 1.1]
        lumen_hu: 420
      - name: D1
        parent: LAD
        parent_at: 0.4
        centreline: {type: tortuous, to: [34, 24, 36], amplitude_mm: 0.90, wavelength_mm: 12}
        radius_mm: 1.0
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 5, plaque: noncalcified, eccentricity: 0.0, angle_deg: 318}
      - {vessel: LAD, at: 0.7, obstruction: 0.7, length_mm: 4, plaque: noncalcified, eccentricity: 0.0, angle_deg: 130}
  - name: tort_02
    size: [110, 110, 100]
    spacing: [0.38, 0.38, 0.45]
    origin: [0, 0, 0]
    background_hu: -100
    imaging: {noise_hu: 30, blur_mm: 0.45, noise_correlation_mm: 0.3}
    vessels:
      - name: LAD
        centreline: {type: tortuous, from: [20, 20, 3], to: [22, 22, 42], amplitude_mm: 2.0, wavelength_mm: 10}
        radius_mm: [1.6, 1.1]
        lumen_hu: 420
      - name: D1
        parent: LAD
        parent_at: 0.4
        centreline: {type: tortuous, to: [34, 24, 36], amplitude_mm: 1.20, wavelength_mm: 10}
        radius_mm: 1.0
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 5, plaque: calcified, eccentricity: 0.5, angle_deg: 183}
      - {vessel: LAD, at: 0.7, obstruction: 0.7, length_mm: 4, plaque: noncalcified, eccentricity: 0.5, angle_deg: 353}
  - name: tort_03
    size: [110, 110, 100]
    spacing: [0.38, 0.38, 0.45]
    origin: [0, 0, 0]
    background_hu: -100
    imaging: {noise_hu: 20, blur_mm: 0.35, noise_correlation_mm: 0.3}
    vessels:
      - name: LAD
        centreline: {type: tortuous, from: [20, 20, 3], to: [22, 22, 42], amplitude_mm: 1.8, wavelength_mm: 14}
        radius_mm: [1.6, 1.1]
        lumen_hu: 420
      - name: D1
        parent: LAD
        parent_at: 0.4
        centreline: {type: tortuous, to: [34, 24, 36], amplitude_mm: 1.08, wavelength_mm: 14}
        radius_mm: 1.0
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 5, plaque: mixed, eccentricity: 0.3, angle_deg: 333}
      - {vessel: LAD, at: 0.7, obstruction: 0.7, length_mm: 4, plaque: noncalcified, eccentricity: 0.3, angle_deg: 271}
  - name: tort_04
    size: [110, 110, 100]
    spacing: [0.38, 0.38, 0.45]
    origin: [0, 0, 0]
    background_hu: -100
    imaging: {noise_hu: 25, blur_mm: 0.4, noise_correlation_mm: 0.3}
    vessels:
      - name: LAD
        centreline: {type: tortuous, from: [20, 20, 3], to: [22, 22, 42], amplitude_mm: 2.2, wavelength_mm: 11}
        radius_mm: [1.6, 1.1]
        lumen_hu: 420
      - name: D1
        parent: LAD
        parent_at: 0.4
        centreline: {type: tortuous, to: [34, 24, 36], amplitude_mm: 1.32, wavelength_mm: 11}
        radius_mm: 1.0
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 5, plaque: noncalcified, eccentricity: 0.6, angle_deg: 14}
      - {vessel: LAD, at: 0.7, obstruction: 0.7, length_mm: 4, plaque: noncalcified, eccentricity: 0.6, angle_deg: 238}
  - name: tort_05
    size: [110, 110, 100]
    spacing: [0.38, 0.38, 0.45]
    origin: [0, 0, 0]
    background_hu: -100
    imaging: {noise_hu: 22, blur_mm: 0.45, noise_correlation_mm: 0.3}
    vessels:
      - name: LAD
        centreline: {type: tortuous, from: [20, 20, 3], to: [22, 22, 42], amplitude_mm: 1.6, wavelength_mm: 9}
        radius_mm: [1.6, 1.1]
        lumen_hu: 420
      - name: D1
        parent: LAD
        parent_at: 0.4
        centreline: {type: tortuous, to: [34, 24, 36], amplitude_mm: 0.96, wavelength_mm: 9}
        radius_mm: 1.0
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 5, plaque: calcified, eccentricity: 0.0, angle_deg: 127}
      - {vessel: LAD, at: 0.7, obstruction: 0.7, length_mm: 4, plaque: noncalcified, eccentricity: 0.0, angle_deg: 332}
  - name: tort_06
    size: [110, 110, 100]
    spacing: [0.38, 0.38, 0.45]
    origin: [0, 0, 0]
    background_hu: -100
    imaging: {noise_hu: 28, blur_mm: 0.38, noise_correlation_mm: 0.3}
    vessels:
      - name: LAD
        centreline: {type: tortuous, from: [20, 20, 3], to: [22, 22, 42], amplitude_mm: 2.0, wavelength_mm: 13}
        radius_mm: [1.6, 1.1]
        lumen_hu: 420
      - name: D1
        parent: LAD
        parent_at: 0.4
        centreline: {type: tortuous, to: [34, 24, 36], amplitude_mm: 1.20, wavelength_mm: 13}
        radius_mm: 1.0
    stenoses:
      - {vessel: LAD, at: 0.3, obstruction: 0.6, length_mm: 5, plaque: noncalcified, eccentricity: 0.4, angle_deg: 26}
      - {vessel: LAD, at: 0.7, obstruction: 0.7, length_mm: 4, plaque: noncalcified, eccentricity: 0.4, angle_deg: 80}
