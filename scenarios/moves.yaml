# The general moves kind on the default hexapod: each axis moved both ways, and two combined
# poses, at zenith and at 45 deg elevation, with and without the payload; checked against the
# requirements of hexapod.yaml. table3.yaml is this kind's preset for the paper's Table 3.
schema_version: 1
kind: moves
description: "+-2 mm and +-0.2 deg on every axis and two combined poses, at 90 and 45 deg elevation, against the hexapod's requirements."
hexapod: hexapod.yaml
parameters:
  plus_minus: {translation_mm: 2, rotation_deg: 0.2}
  poses:
    - {name: "x 1 mm + beta 0.1 deg", x_mm: 1, beta_deg: 0.1}
    - {name: "z -1 mm + gamma 0.2 deg", z_mm: -1, gamma_deg: 0.2}
  elevation_deg: [90, 45]
