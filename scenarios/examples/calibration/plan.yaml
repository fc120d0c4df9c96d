# Which 12 of 96 candidate measurements tell the most about the joints, home zeros and hinge
# stiffness of calibration.yaml, and the σ each parameter would then have.
schema_version: 1
kind: measurement_plan
description: D-optimal choice of 12 tracker readings and pushes from 96 candidates.
hexapod: ../../hexapod.yaml
seed: 5
parameters:
  identify:
    - {key: "geometry.joints.base_mm[*][*]", distribution: normal, sigma_mm: 0.05}
    - {key: "geometry.joints.platform_mm[*][*]", distribution: normal, sigma_mm: 0.05}
    - {key: "legs[*].actuator.length_offset_mm", distribution: normal, sigma_mm: 0.02}
    - {key: hinge.axial_stiffness_N_per_m, group: one, distribution: normal, sigma_percent: 10}
  targets_mm: [[600, 0, 100], [-300, 520, 100], [-300, -520, 100]]
  commands:
    random: {count: 30, translation_mm: 3, rotation_deg: 0.02}
    elevations_deg: [90, 45, 10]
  measure: [points, push]
  pushes:
    - {force_N: [1000, 0, 0]}
    - {force_N: [0, 1000, 0]}
  sigma_position_um: 2
  sigma_push_um: 0.05
  count: 12
