# The paper's measured lateral stiffness (131.6 and 133.0 N/um against 139.71 simulated) explained
# by one factor on the axial stiffness of all twelve hinges (prior: the FEA's value, 20 %).
schema_version: 1
kind: calibration
description: The hinges' shared axial-stiffness factor from the two measured lateral stiffnesses.
hexapod: ../../hexapod.yaml
parameters:
  measurements: paper_lateral_stiffness.csv
  identify:
    - {key: hinge.axial_stiffness_N_per_m, group: one, distribution: normal, sigma_percent: 20}
