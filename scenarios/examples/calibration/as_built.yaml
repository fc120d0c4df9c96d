# A hexapod "as built": joints, home zeros and hinges drawn from assembly tolerances (hexbench's
# own example figures, not the paper's), and what a laser tracker (three targets on the platform)
# and displacement sensors under 1 kN pushes would read, with their noise. Its measurements.csv is
# this folder's measurements.csv, which calibration.yaml fits.
schema_version: 1
kind: measurement_simulation
description: A built hexapod measured by a laser tracker at 24 poses and two elevations, and pushed along x and y.
hexapod: ../../hexapod.yaml
seed: 28
parameters:
  vary:
    - {key: "geometry.joints.base_mm[*][*]", distribution: normal, sigma_mm: 0.05}
    - {key: "geometry.joints.platform_mm[*][*]", distribution: normal, sigma_mm: 0.05}
    - {key: "legs[*].actuator.length_offset_mm", distribution: normal, sigma_mm: 0.02}
    - {key: hinge.axial_stiffness_N_per_m, distribution: normal, sigma_percent: 10}
  targets_mm: [[600, 0, 100], [-300, 520, 100], [-300, -520, 100]]
  commands:
    random: {count: 24, translation_mm: 3, rotation_deg: 0.02}
    elevations_deg: [90, 45]
  measure: [points, push]
  pushes:
    - {force_N: [1000, 0, 0]}
    - {force_N: [0, 1000, 0]}
  sigma_position_um: 2       # a laser tracker at about 1 m
  sigma_push_um: 0.05        # displacement sensors
