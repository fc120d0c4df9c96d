# Lateral stiffness of the hexapod with measured, unequal legs and hinges (measured_legs_hexapod.yaml),
# in the compliant model beside the analytic K of each leg's own values; ../lateral_stiffness.yaml
# is the same test on the default hexapod.
schema_version: 1
kind: lateral_stiffness
description: Push-pull of 0 to 1000 N and back along x and y at the platform origin, legs and hinges unequal.
hexapod: measured_legs_hexapod.yaml
parameters:
  max_force_N: 1000
  steps: 10
  payload: on
