# The default hexapod (../hexapod.yaml) as it might be after acceptance tests of its parts: legs
# and hinges that differ from each other (issue 12). Every value here is hexbench's own example,
# not the paper's; everything not given is the default hexapod's, with its assumptions.
include: ../hexapod.yaml

# A leg's own values on top of the shared sections. Each entry names its leg (1..6, each once)
# and may carry any key of `actuator`, `drive` (not homing_repeatability_um or
# magnetic_scale_resolution_um, which belong to the hexapod) and of `hinge`, as `hinge_base`
# and `hinge_platform`. A hinge key given replaces the shared one; a stiffness in another form
# (stiffness_matrix_SI, notch) replaces the shared form.
legs:
  - leg: 2
    hinge_platform:        # measured on the test bench: a thinner throat than drawn
      axial_stiffness_N_per_m: 2.6e8
      bending_stiffness_Nm_per_rad: 0.98e3
  - leg: 4
    actuator:              # a spare unit with a shorter stroke and its own measured lead
      screw_lead_mm: 1.0004
      stroke_min_mm: -8
      stroke_max_mm: 8
  - leg: 5
    hinge_base:            # measured: stiffer than the FEA in axial and bending
      axial_stiffness_N_per_m: 3.4e8
      bending_stiffness_Nm_per_rad: 1.29e3
    drive:                 # an encoder of half the counts
      encoder_counts_per_rev: 5000
