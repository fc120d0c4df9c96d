schema_version: 1
# A hinge stiffness of 4e-320 N/m (a subnormal number): once accepted as "> 0", then lateral inf N/um, exit 0.
kind: stiffness
hexapod:
  include: ../../../scenarios/hexapod.yaml
  hinge: {axial_stiffness_N_per_m: 4e-320}
parameters:
  point_mm: [0, 0, 0]
