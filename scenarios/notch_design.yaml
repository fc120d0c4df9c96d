# Can two circular notches give the paper's hinge stiffness with the required safety factor?
schema_version: 1
kind: notch_design
description: >-
  Circular-notch hinge (Paros & Weisbord 1965) with the hexapod file's bending and axial
  stiffness, stress checked at the stop against yield over the required safety factor, in 17-4 PH and Ti-6Al-4V.
hexapod: hexapod.yaml
parameters:
  # bending_stiffness_Nm_per_rad, axial_stiffness_N_per_m and stop_angle_deg default to the
  # hexapod file's hinge, required_safety_factor to its requirements.hinge_safety_factor_min.
  radius_min_mm: 1
  radius_max_mm: 50
  thickness_min_mm: 0.2
  thickness_max_mm: 20
  width_min_mm: 1
  width_max_mm: 100
  radii: 12
