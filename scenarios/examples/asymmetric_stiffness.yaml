# Analytic stiffness of the asymmetric example hexapod at its pivot.
schema_version: 1
kind: stiffness
description: Lateral and vertical stiffness of an irregular hexapod at its pivot, K = J^T diag(k_leg) J.
hexapod: asymmetric_hexapod.yaml
parameters:
  point_mm: [0, 0, 0]
