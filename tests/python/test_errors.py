"""Bad input raises what the command line says, with its data."""

import os

import numpy as np
import pytest

import hexbench
from conftest import HEXAPOD_FILE, cli


def bad_hexapod(tmp_path):
    text = open(HEXAPOD_FILE, encoding="utf-8").read()
    assert "axial_stiffness_N_per_m:" in text
    lines = text.splitlines()
    k = next(i for i, l in enumerate(lines) if l.strip().startswith("axial_stiffness_N_per_m:"))
    indent = lines[k][: len(lines[k]) - len(lines[k].lstrip())]
    lines[k] = indent + "axial_stiffness_N_per_m: -5"
    lines.insert(k + 1, indent + "axial_stiffnes_N_per_m: 3")  # a misspelt key
    path = tmp_path / "bad_hexapod.yaml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path, k + 1


def test_a_bad_hexapod_file_raises_what_the_command_line_prints(tmp_path):
    path, line = bad_hexapod(tmp_path)
    with pytest.raises(hexbench.ConfigError) as caught:
        hexbench.Hexapod.load(str(path))
    done = cli("ik", "--hexapod", str(path), check=False)
    assert done.returncode == 2
    assert str(caught.value).strip() == done.stderr.strip()
    e = caught.value
    assert len(e.problems) == 2
    keys = {p.key: p for p in e.problems}
    negative = next(p for k, p in keys.items() if k.endswith("axial_stiffness_N_per_m"))
    assert negative.file == str(path) and negative.line == line and negative.value == "-5"
    assert any(k.endswith("axial_stiffnes_N_per_m") for k in keys)
    assert e.file == str(path) and e.line > 0 and e.key and e.message


def test_from_yaml_names_its_text_and_round_trips(hexapod):
    with pytest.raises(hexbench.ConfigError) as caught:
        hexbench.Hexapod.from_yaml("schema_version: 1\ngeometry: {base_radius_mm: [1, 2]}\n", name="inline.yaml")
    assert caught.value.file == "inline.yaml"
    again = hexbench.Hexapod.from_yaml(hexapod.to_yaml(), name=HEXAPOD_FILE)
    np.testing.assert_array_equal(again.ik(hexapod.home_pose), hexapod.ik(hexapod.home_pose))
    np.testing.assert_array_equal(again.leg_stiffness, hexapod.leg_stiffness)


def test_with_values_is_checked_by_the_strict_reader(hexapod):
    key = "hinge.axial_stiffness_N_per_m"
    nominal = hexapod.values(key)[key]
    softer = hexapod.with_values({key: nominal / 2})
    np.testing.assert_allclose(softer.leg_stiffness, hexapod.leg_stiffness / 2, rtol=1e-12)
    with pytest.raises(hexbench.ConfigError) as caught:
        hexapod.with_values({key: -1.0})
    assert caught.value.key == key and "-1" in caught.value.value
    with pytest.raises(hexbench.ConfigError, match="hinge.no_such_key"):
        hexapod.with_values({"hinge.no_such_key": 1.0})


def test_a_file_that_does_not_exist(tmp_path):
    with pytest.raises(hexbench.ConfigError) as caught:
        hexbench.Hexapod.load(str(tmp_path / "none.yaml"))
    assert caught.value.file.endswith("none.yaml")


def test_bad_arguments_are_value_errors(hexapod):
    ws = hexbench.CompliantModel(hexapod).workspace()
    with pytest.raises(ValueError, match="one of the two"):
        ws.solve()
    with pytest.raises(ValueError, match="finite"):
        ws.solve([np.nan] * 6)
    with pytest.raises(ValueError, match="elevation_deg"):
        ws.solve(hexapod.home_pose, elevation_deg=400)
    with pytest.raises(ValueError, match="damping must be"):
        ws.modes(damping="rayleigh")
    with pytest.raises(ValueError, match="max_iterations"):
        hexbench.CompliantModel(hexapod, max_iterations=0)


def test_a_command_beyond_the_limits_is_refused_as_the_command_line_refuses_it(hexapod):
    ws = hexbench.CompliantModel(hexapod).workspace()
    beyond = hexapod.home_pose + [0.5, 0, 0, 0, 0, 0]
    with pytest.raises(hexbench.LimitError) as caught:
        ws.solve(beyond)
    assert caught.value.violations == hexapod.limit_violations(beyond) and caught.value.violations
    assert "stroke" in str(caught.value)
    done = cli("ik", "--hexapod", HEXAPOD_FILE, "--x-mm", "500", check=False)
    assert done.returncode == 2 and caught.value.violations[0] in done.stderr
    with pytest.raises(hexbench.LimitError):
        ws.compensate(beyond)
    with pytest.raises(hexbench.LimitError):
        ws.modes(beyond)
    # On purpose: solved, with the violations in the solution.
    s = ws.solve(beyond, check_limits=False)
    assert s.limit_violations


def test_with_values_says_a_bad_value_was_given_not_read(hexapod):
    with pytest.raises(hexbench.ConfigError) as caught:
        hexapod.with_values({"hinge.axial_stiffness_N_per_m": -1.0})
    p = caught.value.problems[0]
    assert p.line == 0 and "given to with_values" in p.message


def test_more_bad_arguments(hexapod):
    with pytest.raises(TypeError):
        hexbench.CompliantModel(None)
    ws = hexbench.CompliantModel(hexapod).workspace()
    with pytest.raises(TypeError):
        ws.solve(hexapod.home_pose, payload=None)
    with pytest.raises(ValueError, match="finite"):
        hexbench.CompliantModel(hexapod, residual_tolerance=float("inf"))
    with pytest.raises(ValueError, match="finite"):
        hexapod.limit_violations([np.nan] * 6)
    with pytest.raises(ValueError, match="point"):
        ws.modes().compliance([1.0], point=[np.nan, 0, 0])


def test_a_hexapod_and_a_load_pickle(hexapod, tmp_path):
    import pickle

    again = pickle.loads(pickle.dumps(hexapod))
    np.testing.assert_array_equal(again.ik(hexapod.home_pose), hexapod.ik(hexapod.home_pose))
    assert again.source == hexapod.source
    load = pickle.loads(pickle.dumps(hexbench.Load(force=[1, 2, 3], point=[0, 0, 0.3])))
    np.testing.assert_array_equal(load.force, [1, 2, 3])
    import pathlib

    assert hexbench.Hexapod.load(pathlib.Path(HEXAPOD_FILE)).source == HEXAPOD_FILE  # a path object too
