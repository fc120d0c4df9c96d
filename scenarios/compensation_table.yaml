# An elevation look-up table of pose offsets for the telescope's control system: the offsets that
# cancel the loaded structure's deflection at the platform origin, from horizon to zenith, fitted
# as one polynomial per axis; and how well the nominal table does on hexapods that are not nominal.
schema_version: 1
kind: compensation_table
description: Elevation compensation table of the loaded hexapod, its fits, its check and its robustness.
hexapod: hexapod.yaml
parameters:
  elevation: {from_deg: 0, to_deg: 90, step_deg: 5}
  payload: on
  max_order: 4       # fits of orders 1..4 are reported
  order: 3           # the one written to elevation_table.yaml
  perturbations:     # each alone, both signs, for the robustness table
    payload_mass_percent: 5
    payload_com_mm: 10
    hinge_stiffness_percent: 10
