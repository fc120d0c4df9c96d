# The joints, home zeros and the hinges' axial stiffness fitted to the measurements of a built
# hexapod (measurements.csv, made by as_built.yaml). The priors are the assembly tolerances: a
# tolerance study and a calibration share one description (monte_carlo's vary entries).
schema_version: 1
kind: calibration
description: Forty-three parameters from tracker points and pushes, every fifth measurement held out.
hexapod: ../../hexapod.yaml
parameters:
  measurements: measurements.csv
  targets_mm: [[600, 0, 100], [-300, 520, 100], [-300, -520, 100]]
  identify:
    - {key: "geometry.joints.base_mm[*][*]", distribution: normal, sigma_mm: 0.05}
    - {key: "geometry.joints.platform_mm[*][*]", distribution: normal, sigma_mm: 0.05}
    - {key: "legs[*].actuator.length_offset_mm", distribution: normal, sigma_mm: 0.02}
    - {key: hinge.axial_stiffness_N_per_m, group: one, distribution: normal, sigma_percent: 10}
  threshold: 1
  hold_out: {every: 5}
