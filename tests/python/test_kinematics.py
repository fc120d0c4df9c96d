"""The rigid kinematics from Python against the command line's tables and against themselves."""

import math
import os

import numpy as np
import pytest

import hexbench
from conftest import cli, csv_rows

DEG = math.pi / 180.0
# The ik_table3_poses scenario's poses, as offsets from home (m, rad).
TABLE3_OFFSETS = {
    "home": [0, 0, 0, 0, 0, 0],
    "x 6 mm": [6e-3, 0, 0, 0, 0, 0],
    "y 6 mm": [0, 6e-3, 0, 0, 0, 0],
    "z 6 mm": [0, 0, 6e-3, 0, 0, 0],
    "alpha 0.6 deg": [0, 0, 0, 0.6 * DEG, 0, 0],
    "beta 0.6 deg": [0, 0, 0, 0, 0.6 * DEG, 0],
    "gamma 0.6 deg": [0, 0, 0, 0, 0, 0.6 * DEG],
}


def test_ik_matches_the_ik_table_scenario(hexapod, scenario_results):
    tables = hexbench.read(os.path.join(scenario_results, "ik_table3_poses"), frames=False)
    legs = tables["legs"]
    poses = np.array([hexapod.home_pose + np.array(TABLE3_OFFSETS[name]) for name in legs["pose"][::6]])
    states = hexapod.leg_states(poses)
    pairs = {
        "length_mm": states["length"],
        "delta_length_um": states["delta_length"],
        "active_length_um": states["active_length"],
        "passive_length_um": states["passive_length"],
        "twist_deg": states["passive_rotation"],
        "base_about_n_deg": states["base_about_first_axis"],
        "base_about_m_deg": states["base_about_second_axis"],
        "platform_about_j_deg": states["platform_about_first_axis"],
        "platform_about_k_deg": states["platform_about_second_axis"],
    }
    worst = {}
    for column, ours in pairs.items():
        theirs = legs.si(column).reshape(-1, 6)
        worst[column] = np.max(np.abs(ours - theirs))
    print("largest |python - CLI| per column (SI):", worst)
    # The CSV holds 12 significant digits: 646.874126108 mm is written to 5e-13 m (measured 5.0e-13 m;
    # allowed 5e-12 m), length changes in um to 1e-15 m (measured 4.4e-15 m; allowed 5e-14 m), angles
    # in deg to 1e-14 rad (measured 8.7e-15 rad; allowed 1e-13 rad).
    assert worst["length_mm"] < 5e-12
    for column in ("delta_length_um", "active_length_um", "passive_length_um"):
        assert worst[column] < 5e-14, column
    for column in ("twist_deg", "base_about_n_deg", "base_about_m_deg", "platform_about_j_deg", "platform_about_k_deg"):
        assert worst[column] < 1e-13, column
    np.testing.assert_array_equal(hexapod.ik(poses), states["length"])


def test_vectorised_ik_is_the_single_pose_ik_row_by_row(hexapod):
    rng = np.random.default_rng(3)
    poses = hexapod.home_pose + rng.uniform(-1, 1, (200, 6)) * [6e-3, 6e-3, 6e-3, 0.01, 0.01, 0.01]
    lengths = hexapod.ik(poses)
    assert lengths.shape == (200, 6)
    for k in (0, 57, 199):
        np.testing.assert_array_equal(lengths[k], hexapod.ik(poses[k]))
    assert hexapod.ik(list(poses[5])).shape == (6,)  # a list is a pose too


def test_fk_matches_the_command_line_and_inverts_ik(hexapod):
    delta_um = [12.5, -3.0, 40.0, 7.25, -18.0, 2.0]
    done = cli("fk", "--hexapod", os.path.join(os.path.dirname(hexapod.source), "hexapod.yaml"),
               "--delta-um", *[str(d) for d in delta_um], "--format", "csv")
    row = csv_rows(done.stdout)[0]
    pose = hexapod.fk(hexapod.home_lengths + np.array(delta_um) * 1e-6)
    offset = pose - hexapod.home_pose
    theirs = np.array([float(row[c]) for c in ("dx_um", "dy_um", "dz_um")] * np.array(1e-6))
    angles = np.array([float(row[c]) for c in ("alpha_deg", "beta_deg", "gamma_deg")]) * DEG
    print("fk: |python - CLI|", np.abs(offset[:3] - theirs), np.abs(pose[3:] - angles))
    # The same Newton iteration; the CLI writes 12 significant digits (4e-18 m of a 4 um offset).
    # Measured 2.4e-17 m and 3.3e-17 rad; allowed 3e-16 m and rad.
    assert np.all(np.abs(offset[:3] - theirs) < 3e-16)
    assert np.all(np.abs(pose[3:] - angles) < 3e-16)
    np.testing.assert_allclose(hexapod.ik(pose), hexapod.home_lengths + np.array(delta_um) * 1e-6, rtol=0, atol=1e-13)


def test_fk_that_does_not_converge_raises_with_its_counts(hexapod):
    with pytest.raises(hexbench.NotConverged) as caught:
        hexapod.fk(hexapod.home_lengths * 3.0)
    assert "diverged" in caught.value.status and caught.value.iterations == 0
    assert "far from any pose" in str(caught.value)


def test_jacobian_is_the_derivative_of_ik(hexapod):
    pose = hexapod.home_pose + [2e-3, -1e-3, 3e-3, 0.002, -0.004, 0.003]
    J = hexapod.jacobian(pose)
    step = 1e-6
    numeric = np.column_stack([(hexapod.ik(pose + step * e) - hexapod.ik(pose - step * e)) / (2 * step) for e in np.eye(6)])
    print("jacobian: max |analytic - central difference|", np.max(np.abs(J - numeric)))
    # Central differences at 1e-6: truncation ~ L''' step^2 ~ 1e-12, rounding ~ 1e-16 m / 1e-6 = 1e-10
    # (measured 6.6e-11); 1e-9 allowed.
    assert np.max(np.abs(J - numeric)) < 1e-9
    Jt = hexapod.jacobian(pose, form="twist")
    K = hexapod.stiffness(pose)
    # The same product in another order: rounding, 3e-8 N/m of 1.4e8 (2e-16 of the largest entry).
    assert np.max(np.abs(K - Jt.T @ np.diag(hexapod.leg_stiffness) @ Jt)) < 1e-14 * np.max(np.abs(K))
    with pytest.raises(ValueError, match="form must be"):
        hexapod.jacobian(pose, form="spatial")


def test_bad_poses_are_refused_with_their_shape(hexapod):
    with pytest.raises(ValueError, match=r"not \(5,\)"):
        hexapod.ik(np.zeros(5))
    with pytest.raises(ValueError, match="row 1 has a value that is not a finite number"):
        hexapod.ik(np.array([hexapod.home_pose, [np.nan] * 6]))
