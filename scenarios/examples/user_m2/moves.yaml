# This hexapod's +-2 mm and +-0.2 deg moves on every axis, at zenith and at 45 deg elevation, with
# and without its payload, against the requirements of its hexapod.yaml.
schema_version: 1
kind: moves
description: "+-2 mm and +-0.2 deg on every axis at 90 and 45 deg elevation, against the hexapod's requirements."
hexapod: hexapod.yaml
parameters:
  plus_minus: {translation_mm: 2, rotation_deg: 0.2}
  elevation_deg: [90, 45]
