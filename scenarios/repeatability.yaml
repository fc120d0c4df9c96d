# The paper's bidirectional repeatability test (section 6.4, Fig. 17) on the virtual rig.
schema_version: 1
kind: repeatability
description: 0 -> -S -> 0 -> +S -> 0 five times, S = 0.5 mm along x and 1250 arcsec about z.
hexapod: hexapod.yaml
seed: 1
parameters:
  translation_axis: x
  rotation_axis: gamma
  translation_step_mm: 0.5
  rotation_step_arcsec: 1250
  cycles: 5
  sample_time_s: 2
  settle_time_s: 1
  sensors:    # laser displacement sensors (Fig. 13) and the lab
    resolution_um: 0.03                  # section 6.1
    linear_error_ratio: 3.0e-4           # < ±0.03 % (section 6.1), as a gain error drawn per run
    range_mm: 2                          # section 6.1
    noise_um:
      value: 0.01
      assumption: not in the paper; a third of the resolution, 1 sigma
    sample_rate_Hz:
      value: 100
      assumption: not in the paper; a common rate for such sensors
    gross_error_probability:
      value: 0.002
      assumption: not in the paper; occasional shocks (section 6.3 mentions them), one sample in 500
    gross_error_um:
      value: 1.0
      assumption: not in the paper; a shock's size
    rotation_lever_mm:
      value: 150
      assumption: not in the paper; radius R of the rotation readings of eq. 16, short enough that +-1250 arcsec (R tan = +-0.91 mm) stays inside the sensor's 2 mm range (300 mm would need 3.6 mm)
    vibration_um:
      value: 0.02
      assumption: not in the paper; 1-sigma ambient vibration of the platform against the sensor stand
    thermal_drift_K_per_s:
      value: 1.0e-5
      assumption: not in the paper; 0.036 K per hour of leg temperature
    thermal_gradient_ratio:
      value: 0.5
      assumption: not in the paper; uneven heating across the legs (leg i at 1 + 0.5 cos(2 pi i / 6) times the mean drift)
