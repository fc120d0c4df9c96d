"""The compliant model from Python against the command line: a solve, a compensation, modes and
frequency responses of the default hexapod."""

import math
import os

import numpy as np
import pytest

import hexbench
from conftest import HEXAPOD_FILE, cli, csv_rows

DEG = math.pi / 180.0
ARCSEC = DEG / 3600.0
AXES = ["x", "y", "z", "alpha", "beta", "gamma"]
# A pose error's units as the CLI writes them: um and arcsec.
ERROR_UNIT = np.array([1e-6, 1e-6, 1e-6, ARCSEC, ARCSEC, ARCSEC])


@pytest.fixture(scope="module")
def workspace(hexapod):
    return hexbench.CompliantModel(hexapod).workspace()


@pytest.fixture(scope="module")
def compensated_cli():
    """hexbench ik --compensate at 45 deg, loaded, for a pose 2 mm and 0.1 deg from home."""
    done = cli("ik", "--hexapod", HEXAPOD_FILE, "--x-mm", "2", "--z-mm", "-1", "--beta-deg", "0.1",
               "--compensate", "--elevation-deg", "45", "--payload", "on", "--format", "csv")
    return csv_rows(done.stdout)


def commanded(hexapod):
    return hexapod.home_pose + np.array([2e-3, 0, -1e-3, 0, 0.1 * DEG, 0])


def test_solve_matches_the_command_line(hexapod, workspace, compensated_cli):
    solution = workspace.solve(commanded(hexapod), elevation_deg=45, payload=True)
    theirs = np.array([float(compensated_cli[0][f"rigid_error_{a}_{'um' if k < 3 else 'arcsec'}"])
                       for k, a in enumerate(AXES)]) * ERROR_UNIT
    residual = np.abs(solution.deflection - theirs)
    print("solve: |python - CLI| =", residual, "deflection", solution.deflection)
    # The same solve from the same start: the CLI's 12 significant digits of a 64 um deflection are
    # 3e-16 m; measured 2.4e-17 m and 2.4e-17 rad. Allowed 3e-16 m and rad (the CSV's rounding).
    assert np.all(residual < 3e-16)
    assert np.linalg.norm(solution.deflection[:3]) > 1e-6  # the structure does deflect under 1.2 t at 45 deg
    assert solution.leg_force.shape == (6,) and solution.hinge_bending.shape == (12, 2)
    assert np.all(solution.safety_factor > 1)


def test_compensation_matches_the_command_line(hexapod, workspace, compensated_cli):
    c = workspace.compensate(commanded(hexapod), elevation_deg=45, payload=True)
    active = hexapod.active_length(c.motor_angles)
    theirs = np.array([float(r["compensated_active_um"]) for r in compensated_cli]) * 1e-6
    residual = np.max(np.abs(active - theirs))
    print("compensation: max |python - CLI| active length =", residual, "m; correction", hexapod.active_length(c.correction))
    # The same Newton iteration on the same model: the CLI writes 2115.78501862 um, 1e-14 m; measured
    # 3.8e-15 m. Allowed 5e-14 m.
    assert residual < 5e-14
    assert np.all(np.abs(c.residual[:3]) < 1e-9) and np.all(np.abs(c.residual[3:]) < 4.9e-9)
    assert c.usable and np.max(np.abs(hexapod.active_length(c.correction))) > 1e-7
    reached = workspace.solve(motor_angles=c.motor_angles, elevation_deg=45, guess=commanded(hexapod))
    assert np.max(np.abs(reached.pose[:3] - commanded(hexapod)[:3])) < 2e-9


def test_modes_match_the_modes_scenario(workspace, scenario_results):
    tables = hexbench.read(os.path.join(scenario_results, "modes"), frames=False)
    table = tables["modes"]
    modes = workspace.modes(elevation_deg=90, payload=True)
    n = len(table["frequency_Hz"])
    relative = np.abs(modes.frequency[:n] / table["frequency_Hz"] - 1)
    print("modes: max relative frequency difference", relative.max())
    # The same linearization of the same equilibrium, to the CSV's 12 digits: measured 4.1e-12,
    # allowed 5e-11.
    assert relative.max() < 5e-11
    assert list(modes.names[:n]) == list(table["name"])
    for k, axis in enumerate(["x", "y", "z", "rx", "ry", "rz"]):
        column = f"meff_{axis}_kg" if k < 3 else f"meff_{axis}_kg_m2"
        # Measured 2.1e-12 of the total mass (the CSV's 12 digits); allowed 2e-11.
        np.testing.assert_allclose(modes.effective_mass[:n, k], table[column], rtol=0, atol=2e-11 * modes.total_mass[k])
    # Over all modes the effective masses add up to the mobile mass (an independent check).
    sums = modes.effective_mass.sum(axis=0) / modes.total_mass - 1
    print("effective masses over all modes / total - 1:", sums)
    assert np.all(np.abs(sums) < 2e-14)  # measured 2.0e-15: rounding of the sum of 48 modes


def test_frequency_response_matches_the_modes_scenario(workspace, scenario_results):
    table = hexbench.read(os.path.join(scenario_results, "modes"), frames=False)["frequency_response"]
    frequencies = table["frequency_Hz"]
    compliance = workspace.frequency_response(frequencies, point=[0, 0, 0.3], elevation_deg=90)
    # The CLI's columns: |C| along each axis per unit force (um/N) or moment (urad/(N m)), and |T|.
    worst = 0.0
    for k, axis in enumerate(["x", "y", "z", "rx", "ry", "rz"]):
        column = f"compliance_{axis}_um_per_N" if k < 3 else f"compliance_{axis}_urad_per_Nm"
        worst = max(worst, np.max(np.abs(np.abs(compliance[:, k, k]) * 1e6 / table[column] - 1)))
    transmissibility = workspace.modes(elevation_deg=90).transmissibility(frequencies)
    for k, axis in enumerate(["x", "y", "z"]):
        worst = max(worst, np.max(np.abs(np.abs(transmissibility[:, k, k]) / table[f"transmissibility_{axis}"] - 1)))
    print("frequency response: max relative difference of the magnitudes", worst)
    # The same modes summed the same way, at frequencies read back from 12 digits: near a resonance
    # with the hinges' damping ratio a relative 5e-13 of frequency is 1e-10 of magnitude (measured
    # 1.1e-10). Allowed 1e-9.
    assert worst < 1e-9
    static = workspace.modes(elevation_deg=90).compliance([0.0], point=[0, 0, 0])[0]
    assert np.allclose(static.imag, 0, atol=1e-20)


def test_a_solve_that_does_not_converge_raises_with_its_counts(hexapod):
    ws = hexbench.CompliantModel(hexapod, max_iterations=1).workspace()
    with pytest.raises(hexbench.NotConverged) as caught:
        ws.solve(hexapod.home_pose + [5e-3, 0, 0, 0, 0, 0], elevation_deg=0)
    e = caught.value
    assert e.iterations == 1 and e.residual > 1e-6 and "iteration" in e.status
    assert "did not converge" in str(e)


def test_a_load_moves_the_platform_by_the_model_stiffness(hexapod, workspace):
    home = hexapod.home_pose
    free = workspace.solve(home, gravity=False, payload=False)
    pushed = workspace.solve(home, gravity=False, payload=False, load=hexbench.Load(force=[1000.0, 0, 0]))
    stiffness = 1000.0 / (pushed.pose[0] - free.pose[0])
    print("lateral stiffness at the pivot", stiffness / 1e6, "N/um")
    # Against the analytic K of the hexapod with ideal joints (legs of axial stiffness only): the
    # compliant model's hinges also shear and bend, in series and in parallel with the legs; their
    # net is a little softer (measured -1.0 %). Within 3 %.
    K = hexapod.stiffness(home)
    analytic = 1.0 / np.linalg.inv(K)[0, 0]
    assert abs(stiffness / analytic - 1) < 0.03
    assert free.deflection[0] == pytest.approx(0, abs=1e-12)  # nothing pushes it without the load


def test_a_sweep_over_many_elevations_keeps_a_bounded_number_of_models(hexapod):
    ws = hexbench.CompliantModel(hexapod).workspace()
    first = ws.solve(hexapod.home_pose, elevation_deg=10.0)
    for k in range(40):
        ws.solve(hexapod.home_pose, elevation_deg=10.0 + 0.5 * k)
    assert ws.counters["models"] == 16 and ws.counters["solves"] == 41
    again = ws.solve(hexapod.home_pose, elevation_deg=10.0)  # built again: the same equilibrium
    np.testing.assert_allclose(again.pose, first.pose, rtol=0, atol=1e-15)
