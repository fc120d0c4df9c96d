# The default hexapod with a compliant actuator in series with each leg's hinges: 2e9 N/m, a
# prior guess for a roller screw, nut and housing (hexbench's assumption; the paper models the
# actuator as rigid).
include: ../../hexapod.yaml
actuator:
  axial_stiffness_N_per_m: 2.0e9
