# notch_design with each material's best design refined by FEA (gmsh and CalculiX): the throat
# that gives the bending target in the FEA, and what the FEA then says of its axial, torsion,
# shear and stress. A few minutes: two or three FEA studies per material.
schema_version: 1
kind: notch_design
description: >-
  The paper's hinge stiffness with two circular notches, as notch_design.yaml, each material's best
  design then refined by FEA at level 4.
hexapod: ../hexapod.yaml
parameters:
  radius_min_mm: 1
  radius_max_mm: 50
  thickness_min_mm: 0.2
  thickness_max_mm: 20
  width_min_mm: 1
  width_max_mm: 100
  radii: 12
  fea:
    land_mm: 5    # straight blank between each end face and the notch
    level: 4      # elements through the throat; the study runs levels 1 to 4
