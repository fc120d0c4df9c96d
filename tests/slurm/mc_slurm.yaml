# The Slurm test's Monte Carlo (tests/slurm/slurm_test.sh): small enough for a minute on two
# cores, with every kind of input the default study has.
schema_version: 1
kind: monte_carlo
description: Joints sigma 20 um, hinge bending and axial stiffness +-10 %, payload centre of mass +-10 mm; 48 samples.
hexapod: ../../scenarios/hexapod.yaml
seed: 14
parameters:
  samples: 48
  metrics: [table3, lateral_stiffness, payload_sag, safety]
  vary:
    - {key: "geometry.joints.base_mm[*][*]", distribution: normal, sigma_um: 20}
    - {key: "geometry.joints.platform_mm[*][*]", distribution: normal, sigma_um: 20}
    - {key: "legs[*].hinge_base.bending_stiffness_Nm_per_rad", distribution: uniform, half_width_percent: 10}
    - {key: "legs[*].hinge_platform.bending_stiffness_Nm_per_rad", distribution: uniform, half_width_percent: 10}
    - {key: "payload.center_of_mass_mm[*]", distribution: truncated_normal, sigma_mm: 5, lower_mm: -10, upper_mm: 10}
