# The paper's measured lateral stiffness explained instead by the actuators' axial stiffness in
# series with the hinges (prior 2e9 N/m, 50 %), the hinges at the FEA's value.
schema_version: 1
kind: calibration
description: The actuators' shared axial stiffness from the two measured lateral stiffnesses.
hexapod: hexapod_compliant_actuator.yaml
parameters:
  measurements: paper_lateral_stiffness.csv
  identify:
    - {key: actuator.axial_stiffness_N_per_m, group: one, distribution: normal, sigma_percent: 50}
