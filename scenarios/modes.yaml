# Natural frequencies and frequency responses of the loaded hexapod at zenith, home command.
schema_version: 1
kind: modes
description: Modes, effective masses, compliance and base transmissibility of the loaded platform at zenith.
hexapod: hexapod.yaml
parameters:
  elevation_deg: 90
  payload: on
  modes: 12
  damping: modal            # every mode at the hinges' damping_ratio; or stiffness_proportional
  response:
    force_point_mm: [0, 0, 300]   # the payload's centre of mass, from the pivot, in P
    min_frequency_Hz: 5
    max_frequency_Hz: 1000
    points: 500
