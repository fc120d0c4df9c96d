# The hinge study: how stiff may each hinge stiffness be before a Table 3 bound is crossed?
schema_version: 1
kind: hinge_sweep
description: Bending stiffness from 300 to 30000 N m/rad, and torsion, axial and shear from 0.1x to 10x the default, with and without the payload.
hexapod: hexapod.yaml
parameters:
  sweep:
    - {stiffness: bending, from_Nm_per_rad: 300, to_Nm_per_rad: 30000}
    - {stiffness: torsion, from_factor: 0.1, to_factor: 10}
    - {stiffness: axial, from_factor: 0.1, to_factor: 10}
    - {stiffness: shear, from_factor: 0.1, to_factor: 10}
  points: 9
  spacing: log
  payload: both
  translation_mm: 6
  rotation_deg: 0.6
