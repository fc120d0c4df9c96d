# Natural frequencies of the loaded hexapod at zenith with its hinges from their geometry by FEA
# (fea_hinge_hexapod.yaml); ../modes.yaml is the same with the paper's four hinge values.
schema_version: 1
kind: modes
description: Modes, effective masses, compliance and base transmissibility of the loaded platform at zenith, hinges from their geometry by FEA.
hexapod: fea_hinge_hexapod.yaml
parameters:
  elevation_deg: 90
  payload: on
  modes: 12
  damping: modal
  response:
    force_point_mm: [0, 0, 300]   # the payload's centre of mass, from the pivot, in P
    min_frequency_Hz: 5
    max_frequency_Hz: 1000
    points: 500
