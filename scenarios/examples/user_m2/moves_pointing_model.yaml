# The poses of pointing_model.csv commanded through the compliant model, rigid and compensated,
# with and without the payload, against the requirements of hexapod.yaml.
schema_version: 1
kind: moves
description: The pointing model's poses on this hexapod.
hexapod: hexapod.yaml
parameters:
  csv: pointing_model.csv
  elevation_deg: [30, 60, 90]
