# The hinge study: how stiff may each hinge stiffness be before a Table 3 bound is crossed?
schema_version: 1
kind: hinge_sweep
description: Bending stiffness from 300 to 30000 N m/rad against this hexapod's requirements, with and without the payload.
hexapod: hexapod.yaml
parameters:
  sweep:
    - {stiffness: bending, from_Nm_per_rad: 300, to_Nm_per_rad: 30000}
  points: 9
  spacing: log
  payload: both
  translation_mm: 6
  rotation_deg: 0.6
