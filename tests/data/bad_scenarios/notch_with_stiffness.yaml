schema_version: 1
kind: stiffness
hexapod:
  include: ../../../scenarios/hexapod.yaml
  hinge:
    notch: {radius_mm: 20, min_thickness_mm: 3.363, width_mm: 17.76}
    shear_stiffness_N_per_m: 1.0e8
parameters:
  point_mm: [0, 0, 0]
