# The push-pull test of the paper's section 5 on the asymmetric example hexapod, at its pivot.
schema_version: 1
kind: lateral_stiffness
description: Push-pull of 0 to 1000 N and back along x and y at the pivot of an irregular hexapod.
hexapod: asymmetric_hexapod.yaml
parameters:
  max_force_N: 1000
  steps: 4
  payload: on
