# The paper's Table 3 moves on a hexapod whose legs and hinges differ (measured_legs_hexapod.yaml):
# what the spread of measured parts costs in parasitic errors, against ../table3.yaml.
schema_version: 1
kind: table3
description: Parasitic errors of rigid-IK commands on a hexapod with measured, unequal legs and hinges.
hexapod: measured_legs_hexapod.yaml
parameters:
  translation_mm: 6
  rotation_deg: 0.6
  elevation_deg: 90
