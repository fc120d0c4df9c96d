"""Fixtures of the Python module's tests (CTest runs them, tests/python/CMakeLists.txt).

HEXBENCH_CLI is the hexbench program these tests compare with; HEXBENCH_SOURCE_DIR the tree
whose scenarios they read. Both are set by CTest.
"""

import csv
import io
import os
import subprocess

import pytest

import hexbench

SOURCE_DIR = os.environ.get("HEXBENCH_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("HEXBENCH_CLI", os.path.join(SOURCE_DIR, "build", "sim", "hexbench"))
HEXAPOD_FILE = os.path.join(SOURCE_DIR, "scenarios", "hexapod.yaml")


def cli(*arguments, check=True):
    """Runs the hexbench program (never through a shell); returns the finished process."""
    done = subprocess.run([CLI, *arguments], capture_output=True, text=True, timeout=600)
    if check and done.returncode != 0:
        raise AssertionError(f"hexbench {' '.join(arguments)} exited {done.returncode}:\n{done.stderr}")
    return done


def csv_rows(text):
    """The rows of CSV text as dicts (the CLI's --format csv)."""
    return list(csv.DictReader(io.StringIO(text)))


@pytest.fixture(scope="session")
def hexapod():
    return hexbench.Hexapod.load(HEXAPOD_FILE)


@pytest.fixture(scope="session")
def scenario_results(tmp_path_factory):
    """The CLI's result folders of the scenarios the parity tests compare with, run once."""
    out = tmp_path_factory.mktemp("cli_results")
    names = ["ik_table3_poses", "modes"]
    cli("run", *[os.path.join(SOURCE_DIR, "scenarios", n + ".yaml") for n in names], "--out", str(out), "--jobs", "2")
    return out
