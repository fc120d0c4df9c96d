"""hexbench.run and hexbench.read: a scenario run from Python as the command line runs it."""

import os

import numpy as np
import pytest

import hexbench
from conftest import SOURCE_DIR, cli


def test_run_writes_what_the_command_line_writes(tmp_path):
    scenario = os.path.join(SOURCE_DIR, "scenarios", "stiffness.yaml")
    outcomes = hexbench.run(scenario, out=tmp_path / "py")
    assert [o.status for o in outcomes] == ["ok"] and outcomes[0].folder
    cli("run", scenario, "--out", str(tmp_path / "cli"))
    ours = hexbench.read(outcomes[0].folder, frames=False)
    theirs = hexbench.read(tmp_path / "cli" / "stiffness", frames=False)
    assert ours.keys() == theirs.keys() and ours
    for name, table in ours.items():
        assert table.keys() == theirs[name].keys()
        for column, values in table.items():
            if values.dtype == object:
                assert list(values) == list(theirs[name][column])
            else:
                np.testing.assert_array_equal(values, theirs[name][column])


@pytest.fixture(scope="module")
def ik_table_folder(tmp_path_factory):
    """The ik_table3_poses scenario, run once from Python."""
    out = tmp_path_factory.mktemp("ik_table")
    return hexbench.run(os.path.join(SOURCE_DIR, "scenarios", "ik_table3_poses.yaml"), out=out)[0].folder


def test_read_gives_units_and_si(ik_table_folder):
    legs = hexbench.read(ik_table_folder, frames=False)["legs"]
    assert legs.units["length_mm"] == "mm" and legs.units["leg"] is None
    np.testing.assert_allclose(legs.si("length_mm"), legs["length_mm"] * 1e-3)
    assert legs["status"][0] == "ok"


def test_a_bad_scenario_raises_with_the_exit_code(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("schema_version: 1\nkind: no_such_kind\nhexapod: hexapod.yaml\n", encoding="utf-8")
    with pytest.raises(hexbench.ScenarioError) as caught:
        hexbench.run(bad, out=tmp_path / "out")
    assert caught.value.exit_code == 2
    assert caught.value.outcomes[0].status == "bad input" and "no_such_kind" in str(caught.value)
    assert not (tmp_path / "out" / "bad").exists()  # nothing half-written


def test_read_refuses_a_folder_without_a_record(tmp_path):
    with pytest.raises(FileNotFoundError, match="not a hexbench result folder"):
        hexbench.read(tmp_path)


def test_read_gives_data_frames_with_units_when_pandas_is_installed(ik_table_folder):
    pandas = pytest.importorskip("pandas")
    frame = hexbench.read(ik_table_folder)["legs"]  # frames=None: pandas is there
    assert isinstance(frame, pandas.DataFrame)
    assert frame.attrs["units"]["length_mm"] == "mm"
    table = hexbench.read(ik_table_folder, frames=False)["legs"]
    np.testing.assert_array_equal(frame["length_mm"].to_numpy(), table["length_mm"])


def test_every_result_column_unit_is_read_whole():
    """A compound unit (N_per_um, urad_per_Nm) must not be read as its last part (um, Nm)."""
    golden = os.path.join(SOURCE_DIR, "results", "golden")
    checked = 0
    for scenario in sorted(os.listdir(golden)):
        for name in sorted(os.listdir(os.path.join(golden, scenario))):
            if not name.endswith(".csv") or name.endswith(".tolerances.csv"):
                continue
            with open(os.path.join(golden, scenario, name), encoding="utf-8") as f:
                header = f.readline().strip().split(",")
            for column in header:
                unit = hexbench.unit_of(column)
                if "_per_" in column:
                    assert unit is not None and "/" in unit[0], (scenario, name, column, unit)
                    checked += 1
    assert checked > 20
    assert hexbench.unit_of("K_x_Nm_per_um") == ("N·m/µm", pytest.approx(1e6))
    assert hexbench.unit_of("compliance_rx_urad_per_Nm")[1] == pytest.approx(1e-6)
    assert hexbench.unit_of("shape_rx_urad")[1] == pytest.approx(1e-6)
