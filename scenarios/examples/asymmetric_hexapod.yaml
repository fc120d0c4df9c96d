# An asymmetric hexapod of hexbench's own, for the tests and as an example of a hexapod given by
# its joint coordinates (issue 12). It is not the paper's: every value other than the geometry is
# the default hexapod's (../hexapod.yaml), with its assumptions.
schema_version: 1

geometry:
  # Twelve hinge centres, as a vendor's drawing or a controller's configuration gives them (mm, in
  # B; the platform's at home). Leg i joins base_mm[i] to platform_mm[i]. Deliberately irregular:
  # no two legs alike, the hinge planes not flat, to exercise everything the symmetric layout hides.
  joints:
    base_mm: [
        [544.647, -76.545, 0.000],
        [540.918, 144.939, 5.000],
        [-163.779, 504.060, -3.000],
        [-442.973, 358.713, 0.000],
        [-360.832, -415.090, 4.000],
        [-75.153, -534.745, 0.000]]
    platform_mm: [
        [272.799, -292.541, 541.300],
        [252.421, 323.084, 538.000],
        [146.097, 361.602, 544.000],
        [-397.809, 41.811, 541.300],
        [-412.283, -80.140, 536.500],
        [148.478, -349.792, 545.000]]
    # platform_origin_mm: P's origin at home (default the centroid of platform_mm)
    # base_axes, platform_axes: hinge first axes (default horizontal, perpendicular to the leg)
  # The commanded and reported point, in P: 300 mm above the platform hinges, where a mirror
  # vertex might be.
  pivot_mm: [0, 0, 300]

actuator:
  screw_lead_mm: 1.0      # planetary roller screw Ø40 mm, lead 1 mm (section 2)
  screw_hand:
    value: right
    assumption: the paper gives eq. 13 for both hands but not the hand it built; right hand is the common standard
  stroke_min_mm:
    value: -10
    assumption: stroke not given; ±10 mm covers the 6 mm moves of Table 3 with margin
  stroke_max_mm:
    value: 10
    assumption: stroke not given; ±10 mm covers the 6 mm moves of Table 3 with margin
  # axial_stiffness_N_per_m: leave out for a rigid actuator, as in the paper's co-simulation,
  # where only the hinges were flexible.

hinge:      # every one of the twelve flexure hinges (hinge_model/); frame: x, y bending axes, z leg
  material: 17-4PH                       # section 3 (Ti-6Al-4V is the alternative it rejected)
  axial_stiffness_N_per_m: 3.15e8        # FEA, section 3
  bending_stiffness_Nm_per_rad: 1.17e3   # FEA, section 3, about each of the two hinge axes
  torsion_stiffness_Nm_per_rad:
    value: 7.7e2
    assumption: not in the paper; Saint-Venant torsion of two circular notches (R 20 mm) sized by hexbench's notch design to the paper's axial and bending stiffness; with the throat's warping held the same notches give 1.2e3, and the FEA of a square bar with the paper's stiffness 1.74e3 (docs/physics.md)
  shear_stiffness_N_per_m:
    value: 1.0e8
    assumption: not in the paper; Timoshenko shear of the same two notches in series, without the throats' S-bending (with it, 3.4e7)
  # stiffness_matrix_SI: a full symmetric 6x6 from FEA instead of the four values above, rows
  # and columns in the order [bend x, bend y, torsion, shear x, shear y, axial] (N·m/rad, N/rad, N/m)
  # notch: {radius_mm: 20, min_thickness_mm: 3.363, width_mm: 17.76}
  #   instead of the four values and the stress keys below (stress_at_limit_MPa, throat_area_mm2,
  #   torsion_section_modulus_mm3): a hinge of two alike orthogonal circular notches, its
  #   stiffness and stress from the notch model (Paros & Weisbord 1965; hinge_model/notch_flexure.h)
  rotation_limit_deg: 2.5                # mechanical stop of the limiting groove, section 3
  stop_stiffness_Nm_per_rad:
    value: 1.17e5
    assumption: not in the paper; the closed groove taken as 100 times the bending stiffness; acts only once a hinge reaches its stop, which the kinds refuse to command
  stress_at_limit_MPa: 574               # FEA von Mises stress at the rotation limit, section 3
  throat_area_mm2:
    value: 60
    assumption: not in the paper; throat b·t of the same designed notch, for the axial stress
  torsion_section_modulus_mm3:
    value: 60
    assumption: not in the paper; torsion modulus of the same throat, for the torsional shear
  # Drift of the rotation centre with the bend (hinge_model/pivot.h), in each hinge's frame (z from
  # the base toward the platform); the compliant model moves the centre by it.
  pivot_drift_along_m_per_rad: 0         # the paper fixes the shaft at the geometric centre (Fig. 5)
  pivot_drift_across_m_per_rad: 0
  # Damping: the static kinds have none; the modes kind's frequency responses use the ratio for
  # every mode (damping: modal) or as stiffness-proportional damping at the reference frequency
  # (damping: stiffness_proportional).
  damping_ratio:
    value: 0.02
    assumption: not in the paper; a typical structural damping ratio for steel flexures
  damping_reference_frequency_Hz:
    value: 50
    assumption: not in the paper; near the first modes of the loaded platform (47-113 Hz in docs/physics.md)

platform:   # the moving platform alone, in frame P (origin at the centre of its hinge plane)
  mass_kg:
    value: 100
    assumption: not in the paper; a steel ring of about 1 m diameter for a 1.2 t mirror
  center_of_mass_mm:
    value: [0, 0, 30]
    assumption: not in the paper; a plate a few centimetres thick above the hinge plane
  principal_inertia_kg_m2:
    value: [12, 12, 24]
    assumption: not in the paper; a 100 kg plate of 0.7 m radius (I_zz = m·r²/2, I_xx = I_yy = m·r²/4); the statics do not depend on it, the modes do

payload:    # mirror and cell, in frame P
  mass_kg: 1200                          # 1.2 t optical load (sections 2 and 5)
  center_of_mass_mm:
    value: [0, 0, 300]
    assumption: not in the paper; mirror and cell centroid 0.3 m above the platform hinge plane
  principal_inertia_kg_m2:
    value: [133, 133, 254]
    assumption: not in the paper; a uniform disc of 1.3 m diameter and 0.25 m thickness; the statics do not depend on it, the modes do

drive:      # per leg: torque motor -> harmonic drive -> roller screw, incremental motor encoder (Fig. 2)
  harmonic_ratio:
    value: 100
    assumption: not in the paper; a common harmonic-drive ratio, which with the next line gives 1 nm of leg per count
  encoder_counts_per_rev:
    value: 10000
    assumption: not in the paper; a 2500-line incremental encoder read in quadrature
  dead_band_counts:
    value: 1
    assumption: not in the paper; the position loop settles within one count
  transmission_error_arcsec:
    value: 30
    assumption: not in the paper; half an arc minute at the output, the order of a precision harmonic drive
  lost_motion_arcsec:
    value: 20
    assumption: not in the paper; a preloaded harmonic drive's lost motion at the output (about 15 nm of leg)
  smallest_step_nm:
    value: 20
    assumption: not in the paper; stick-slip of the preloaded roller screw
  lead_error_periodic_um:
    value: 0.5
    assumption: not in the paper; once-per-turn lead error of a ground roller screw
  lead_error_cumulative_ratio:
    value: 2.0e-5
    assumption: not in the paper; 6 um per 300 mm, a G1 lead accuracy
  thermal_expansion_um_per_K:
    value: 7.2
    assumption: not in the paper; a 0.65 m steel leg at 11e-6 per K
  homing_repeatability_um:
    value: 1.0
    assumption: not in the paper; 1-sigma repeatability of a hall switch, before the encoder takes over
  magnetic_scale_resolution_um: 0    # the magnetic grid of Fig. 2 as an absolute leg reading; 0 = not used

leg_bodies:
  housing_mass_kg:
    value: 12
    assumption: not in the paper; torque motor, harmonic drive and housing (Fig. 2)
  screw_mass_kg:
    value: 2
    assumption: not in the paper; a Ø40 mm steel screw about 0.2 m long
  nut_mass_kg:
    value: 3
    assumption: not in the paper; roller nut and output rod
