"""Running scenarios and reading their result folders."""

import csv
import importlib.util
import json
import os
from dataclasses import dataclass

import numpy as np

from . import _core
from ._errors import ScenarioError


@dataclass(frozen=True)
class Outcome:
    """One scenario of a run: its result folder (when it wrote one), status and summary line."""

    file: str
    name: str
    status: str  # "ok", "incomplete", "bad input", "FEA failed", "internal error", "stopped"
    exit_code: int  # what `hexbench run` would exit with for this scenario alone
    summary: str
    seconds: float
    solves: int
    failed_solves: int
    folder: str  # <out>/<name>, or "" when nothing was written


def run(scenario, out="results", jobs=1, hexapod=None):
    """Runs scenario files (a path, a folder of them, or a list) as ``hexbench run`` does.

    Results go to ``<out>/<scenario name>/``, each written whole or not at all. Returns the
    outcomes as :class:`Outcome`; raises :class:`ScenarioError` (with every outcome and the
    command line's exit code) when a scenario has bad input, failed solves or an error, and
    ConfigError before running anything for an output folder it may not write.
    ``hexapod``: a hexapod file that replaces every scenario's own (``run --hexapod``).
    """
    paths = [scenario] if isinstance(scenario, (str, os.PathLike)) else list(scenario)
    paths = [os.fspath(p) for p in paths]
    if not paths:
        raise ValueError("hexbench.run: no scenario given")
    out = os.fspath(out)
    command_line = ["python", "hexbench.run"] + paths + ["--out", out]
    rows = _core._run(paths, out, int(jobs), os.fspath(hexapod) if hexapod else "", command_line)
    outcomes = [Outcome(folder=os.path.join(out, r["name"]) if r["written"] else "",
                        **{k: v for k, v in r.items() if k != "written"}) for r in rows]
    failed = [o for o in outcomes if o.exit_code != 0]
    if failed:
        text = "\n".join(f"{o.name}: {o.status}: {o.summary}" for o in failed)
        raise ScenarioError(text, outcomes, max(o.exit_code for o in failed))
    return outcomes


class Table(dict):
    """A result table: column name -> numpy array (float, NaN where a cell is empty; text as str).

    ``units``: column -> unit symbol from its name's suffix ("mm", "µm", "deg"), None without one;
    ``si(column)``: the column in SI; ``title``, ``notes``; ``to_pandas()``.
    """

    def __init__(self, name, columns, title="", notes=""):
        super().__init__(columns)
        self.name, self.title, self.notes = name, title, notes
        self.units = {}
        self._to_si = {}
        for column in self:
            unit = _core.unit_of(column)
            self.units[column] = unit[0] if unit else None
            self._to_si[column] = unit[1] if unit else 1.0

    def si(self, column):
        """The column converted to SI (m, rad, N/m, ...) by its name's unit."""
        return self[column] * self._to_si[column]

    def to_pandas(self):
        import pandas  # noqa: PLC0415 (optional)

        frame = pandas.DataFrame(dict(self))
        frame.attrs.update(name=self.name, title=self.title, notes=self.notes, units=dict(self.units))
        return frame

    def __repr__(self):
        return f"<hexbench.Table {self.name}: {len(self)} columns, {len(next(iter(self.values()), []))} rows>"


def _column(cells):
    try:
        return np.array([float(c) if c != "" else np.nan for c in cells], dtype=float)
    except ValueError:
        return np.array(cells, dtype=object)


def _read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    return {name: _column([r[k] if k < len(r) else "" for r in body]) for k, name in enumerate(header)}


def read(folder, frames=None):
    """The tables of a result folder (what ``hexbench run`` wrote for one scenario).

    Returns {table name: Table}, each a dict of numpy arrays with its units; with ``frames=True``,
    or ``frames=None`` when pandas is installed, pandas DataFrames instead (units in
    ``frame.attrs['units']``). The record (record.json) names the tables; their CSV holds them.
    """
    folder = os.fspath(folder)
    record_path = os.path.join(folder, "record.json")
    if not os.path.isfile(record_path):
        raise FileNotFoundError(f"{folder}: no record.json here: not a hexbench result folder")
    with open(record_path, encoding="utf-8") as f:
        record = json.load(f)
    listed = record.get("tables")
    if listed is None:  # a golden folder's record holds no tables: every CSV beside it is one
        listed = [{"name": n[:-4]} for n in sorted(os.listdir(folder))
                  if n.endswith(".csv") and not n.endswith(".tolerances.csv")]
    if frames is None:
        frames = importlib.util.find_spec("pandas") is not None
    tables = {}
    for entry in listed:
        name = entry["name"]
        path = os.path.join(folder, entry.get("csv", name + ".csv"))
        table = Table(name, _read_csv(path), entry.get("title", ""), entry.get("notes", ""))
        tables[name] = table.to_pandas() if frames else table
    return tables

