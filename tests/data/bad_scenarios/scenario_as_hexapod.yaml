schema_version: 1
# A scenario file given where a hexapod belongs: it listed missing sections only.
kind: stiffness
hexapod: ../../../scenarios/stiffness.yaml
parameters:
  point_mm: [0, 0, 0]
