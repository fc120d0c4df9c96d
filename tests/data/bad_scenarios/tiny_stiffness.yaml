schema_version: 1
# A hinge of 1e-3 N/m, far below any real flexure: refused by its range, with the reason.
kind: stiffness
hexapod:
  include: ../../../scenarios/hexapod.yaml
  hinge: {axial_stiffness_N_per_m: 1e-3}
parameters:
  point_mm: [0, 0, 0]
