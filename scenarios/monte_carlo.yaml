# The tolerance study: what does the hexapod we will build do? Every joint machined to sigma
# 20 um in each coordinate, each hinge's axial and bending stiffness within +-10 % of the FEA's,
# the payload's centre of mass known to +-10 mm; Table 3 (rigid commands and commands compensated
# on the nominal model), lateral stiffness, sag, safety and first modes per sample.
# For more samples on a cluster: hexbench slurm scenarios/monte_carlo.yaml --shards N --submit.
schema_version: 1
kind: monte_carlo
description: Joints sigma 20 um, hinge axial and bending stiffness +-10 %, payload centre of mass +-10 mm; 200 samples.
hexapod: hexapod.yaml
seed: 2026
parameters:
  samples: 200
  metrics: [table3, table3_compensated, lateral_stiffness, payload_sag, safety, first_mode]
  translation_mm: 6
  rotation_deg: 0.6
  push_N: 1000
  vary:
    - {key: "geometry.joints.base_mm[*][*]", distribution: normal, sigma_um: 20}
    - {key: "geometry.joints.platform_mm[*][*]", distribution: normal, sigma_um: 20}
    - {key: "legs[*].hinge_base.bending_stiffness_Nm_per_rad", distribution: uniform, half_width_percent: 10}
    - {key: "legs[*].hinge_platform.bending_stiffness_Nm_per_rad", distribution: uniform, half_width_percent: 10}
    - {key: "legs[*].hinge_base.axial_stiffness_N_per_m", distribution: uniform, half_width_percent: 10}
    - {key: "legs[*].hinge_platform.axial_stiffness_N_per_m", distribution: uniform, half_width_percent: 10}
    - {key: "payload.center_of_mass_mm[*]", distribution: uniform, half_width_mm: 10}
