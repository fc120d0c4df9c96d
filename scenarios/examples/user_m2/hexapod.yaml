# user_m2: an example of a user's own hexapod, started with `hexbench init user_m2` and edited:
# its layout, hinge and payload, its own requirements (an error budget), and the template's
# values it keeps, still marked as assumptions. Its scenarios: moves.yaml (+-2 mm, +-0.2 deg),
# moves_pointing_model.yaml (30 poses of pointing_model.csv at three elevations), hinge_sweep.yaml.
#
# (As `hexbench init` wrote it:)
#
# Every value below is a template value taken from the paper's hexapod and marked as an
# assumption, with what it was calibrated for: replace each with your hexapod's and drop the
# {value, assumption} wrapper (or keep it, with your own reason, for a value you assume). Units
# are in the key names. Until you declare requirements, no result passes or fails.
# Check it with `hexbench ik --hexapod hexapod.yaml`, run everything with `hexbench run .`
# (docs/reference.md lists every key).
schema_version: 1

geometry:
  # The symmetric 6-6 layout: base pairs centred at azimuth offset + 120 deg * k, platform pairs at
  # offset + 60 deg + 120 deg * k. `hexbench init NAME --joints` writes the hinge centres instead.
  base_radius_mm: 480   # drawing M2-HX-100 rev C
  platform_radius_mm: 320   # drawing M2-HX-100 rev C
  base_pair_separation_deg: 24   # drawing M2-HX-100 rev C
  platform_pair_separation_deg: 16   # drawing M2-HX-100 rev C
  height_mm: 450   # drawing M2-HX-100 rev C
  azimuth_offset_deg: {value: 0, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); base pair 1 centred on x"}
  # pivot_mm: [0, 0, 0]   # the point of P whose pose is commanded (default P's origin)

actuator:
  screw_lead_mm: {value: 1.0, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a planetary roller screw of 1 mm lead"}
  screw_hand: {value: right, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); the common hand; eq. 13 takes either"}
  stroke_min_mm: {value: -10, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); covers the paper's 6 mm moves with margin"}
  stroke_max_mm: {value: 10, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); covers the paper's 6 mm moves with margin"}
  # axial_stiffness_N_per_m: leave out for a rigid actuator in series with the hinges

hinge:      # every one of the twelve flexure hinges
  material: {value: 17-4PH, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); the paper's hinge material; 17-4PH or Ti-6Al-4V"}
  axial_stiffness_N_per_m: 2.6e8   # our hinge FEA, report HF-7
  bending_stiffness_Nm_per_rad: 900   # our hinge FEA, report HF-7
  torsion_stiffness_Nm_per_rad: {value: 7.7e2, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); Saint-Venant torsion of the notch design sized to the paper's hinge (1.2e3 with the throat's warping held)"}
  shear_stiffness_N_per_m: {value: 1.0e8, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); Timoshenko shear of the notch design sized to the paper's hinge (3.4e7 with its S-bending)"}
  rotation_limit_deg: {value: 2.5, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); the paper's mechanical stop"}
  stop_stiffness_Nm_per_rad: {value: 1.17e5, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); 100 times the paper's bending stiffness"}
  stress_at_limit_MPa: {value: 574, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); the paper's FEA stress of its hinge at its stop: with another hinge this is wrong"}
  throat_area_mm2: {value: 60, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); the throat of the paper's hinge"}
  torsion_section_modulus_mm3: {value: 60, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); the throat of the paper's hinge"}
  # notch: {radius_mm: ..., min_thickness_mm: ..., width_mm: ...} instead of the four stiffness values
  #   and the three stress keys: stiffness and stress both follow the notch (hexbench list: notch_design)
  pivot_drift_along_m_per_rad: 0
  pivot_drift_across_m_per_rad: 0
  damping_ratio: {value: 0.02, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a typical structural damping ratio for steel flexures"}
  damping_reference_frequency_Hz: {value: 50, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); near the paper's hexapod's first loaded modes"}

platform:   # the moving platform alone, in frame P
  mass_kg: {value: 100, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a steel ring for a 1.2 t mirror"}
  center_of_mass_mm: {value: [0, 0, 30], assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a plate above the hinge plane"}
  principal_inertia_kg_m2: {value: [12, 12, 24], assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a 100 kg plate of 0.7 m radius"}

payload:    # mirror and cell, in frame P
  mass_kg: 600   # our M2 and its cell, drawing M2-CELL-01
  center_of_mass_mm: {value: [0, 0, 300], assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); the paper's mirror and cell"}
  principal_inertia_kg_m2: {value: [133, 133, 254], assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a uniform disc of 1.3 m by 0.25 m"}

drive:      # per leg: motor, harmonic drive, roller screw, motor encoder
  harmonic_ratio: {value: 100, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); 1 nm of leg per count with the next line"}
  encoder_counts_per_rev: {value: 10000, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a 2500-line encoder in quadrature"}
  dead_band_counts: {value: 1, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a loop that settles within one count"}
  transmission_error_arcsec: {value: 30, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a precision harmonic drive"}
  lost_motion_arcsec: {value: 20, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a preloaded harmonic drive"}
  smallest_step_nm: {value: 20, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); stick-slip of a preloaded roller screw"}
  lead_error_periodic_um: {value: 0.5, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a ground roller screw"}
  lead_error_cumulative_ratio: {value: 2.0e-5, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a G1 lead accuracy"}
  thermal_expansion_um_per_K: {value: 7.2, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a 0.65 m steel leg"}
  homing_repeatability_um: {value: 1.0, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a hall switch"}
  magnetic_scale_resolution_um: 0   # 0: no absolute leg scale

leg_bodies:
  housing_mass_kg: {value: 12, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); the paper's motor, drive and housing"}
  screw_mass_kg: {value: 2, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a 40 mm roller screw"}
  nut_mass_kg: {value: 3, assumption: "template value, the paper's hexapod (scenarios/hexapod.yaml); a roller nut and rod"}

# What this hexapod must meet: every pass or fail hexbench reports comes from here, and
# nothing is judged until you declare it. Each a number in the key's unit or
# {value: ..., source: "your error budget, section ..."}; move and mode requirements for both
# load cases here, or per case under platform_alone: / with_payload:; a move requirement one
# number for every axis or a list of three for the commanded axis. Uncomment the section and
# the lines you need, and set your values:
requirements:
  translation_error_max_um: {value: 5, source: "M2 error budget EB-2 section 3.1"}
  parasitic_rotation_max_arcsec: {value: 0.5, source: "EB-2 section 3.2"}
  rotation_error_max_arcsec: {value: 0.5, source: "EB-2 section 3.2"}
  parasitic_translation_max_um: {value: 3, source: "EB-2 section 3.1"}
  with_payload:
    translation_error_max_um: {value: [5, 5, 15], source: "EB-2 section 3.1, z with the mirror's sag"}
    parasitic_translation_max_um: {value: 15, source: "EB-2 section 3.1"}
  lateral_stiffness_min_N_per_um: {value: 60, source: "EB-2 section 4"}
  hinge_safety_factor_min: {value: 1.5, source: "our design rule DR-12"}
  first_mode_min_Hz: {value: 30, source: "telescope control bandwidth, EB-2 section 5"}
#   translation_error_max_um: 4            # along a commanded translation
#   parasitic_rotation_max_arcsec: 0.6     # uncommanded rotations of a translation move
#   rotation_error_max_arcsec: 0.65        # along a commanded rotation
#   parasitic_translation_max_um: 1.3      # uncommanded translations of a rotation move
#   with_payload: {translation_error_max_um: [4, 4, 20]}
#   lateral_stiffness_min_N_per_um: 80
#   hinge_safety_factor_min: 1.4           # at the stop and at the commanded poses
#   first_mode_min_Hz: 40
#   first_platform_mode_min_Hz: 40
#   workspace_translation_min_mm: 6        # reach +- from home along each axis
#   workspace_rotation_min_deg: 0.6
#   compensated_translation_max_um: 0.01   # what compensation leaves
#   compensated_rotation_max_arcsec: 0.01
#   resolution_max_um: 0.5
#   resolution_max_arcsec: 0.5
#   repeatability_max_um: 0.5              # +-
#   repeatability_max_arcsec: 0.5

# Published or measured figures to compare with, each with its source (optional):
# references:
#   lateral_stiffness_x_measured_N_per_um: {value: 131.6, source: "acceptance test 2026-03"}
