# Lateral stiffness of the hexapod whose hinges are the FEA's 6×6 of the paper's hinge as a part
# (fea_hinge_hexapod.yaml); ../lateral_stiffness.yaml is the same test with the paper's four values.
schema_version: 1
kind: lateral_stiffness
description: Push-pull of 0 to 1000 N and back along x and y at the platform origin, hinges from their geometry by FEA.
hexapod: fea_hinge_hexapod.yaml
parameters:
  max_force_N: 1000
  steps: 10
  payload: on
