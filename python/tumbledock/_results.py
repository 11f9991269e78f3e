"""Results as Python objects: tables of numpy columns and a run's outputs read from its folder.

Everything here reads what the C++ writers wrote (report.json, trajectory.csv, cases.jsonl,
evaluations.jsonl), so a result from Python is the CLI's result, byte for byte.
"""
import csv
import io
import json

import numpy as np

from . import _tumbledock as _core


class Table(dict):
    """Columns of equal length, {name: numpy array}: pass it to pandas.DataFrame as it is.

    Column names are the record's paths ("metrics.peak_wheel_momentum",
    "parameters.misalignment_direction[0]"); .units maps each to its unit ("-": dimensionless,
    "": text) and .types to integer, number, boolean (int8: 1, 0, -1 missing) or text.
    """

    def __init__(self, columns, units=None, types=None):
        super().__init__(columns)
        self.units = dict(units or {})
        self.types = dict(types or {})

    @property
    def rows(self):
        return len(next(iter(self.values()))) if self else 0

    @classmethod
    def _from_core(cls, d):
        return cls(d["columns"], d["units"], d["types"])

    def __repr__(self):
        return f"<tumbledock.Table {self.rows} rows × {len(self)} columns>"


def _trajectory(text):
    """trajectory.csv as {column name: float64 array} (every column of it is numeric). Its
    columns are SI, named by symbol, not by unit (report/simulation_output.cpp; docs/python.md
    lists them), so no units are guessed here."""
    reader = csv.reader(io.StringIO(text))
    names = next(reader)
    data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2)
    data = data.reshape(-1, len(names))
    return Table({n: np.ascontiguousarray(data[:, i]) for i, n in enumerate(names)},
                 {}, {n: "number" for n in names})


class Result:
    """A run's outputs: .report (report.json as a dict), .trajectory (simulations),
    .cases (campaigns), .evaluations (worstcase, design, sizing), each None when the run has
    none; .directory (None for a run into a temporary folder); .exit_code (the CLI's, for a run).
    """

    def __init__(self, directory, report, trajectory, cases, evaluations, exit_code=None):
        self.directory = directory
        self.report = report
        self.trajectory = trajectory
        self.cases = cases
        self.evaluations = evaluations
        self.exit_code = exit_code

    @property
    def kind(self):
        return self.report.get("kind") if self.report else None

    @property
    def table(self):
        """The cases or the evaluations, whichever the run has."""
        return self.cases if self.cases is not None else self.evaluations

    def __repr__(self):
        parts = [f"{k} {v.rows}" for k, v in
                 (("trajectory", self.trajectory), ("cases", self.cases),
                  ("evaluations", self.evaluations)) if v is not None]
        return f"<tumbledock.Result {self.kind} {', '.join(parts)}>"


def read_folder(directory):
    """Reads an output folder (finished, committed or stopped) into a Result."""
    directory = str(directory)
    text = _core.read_inside(directory, "report.json")
    report = json.loads(text) if text is not None else None
    text = _core.read_inside(directory, "trajectory.csv")
    trajectory = _trajectory(text.decode()) if text is not None else None
    cases = evaluations = None
    found = _core.find_table(directory)
    if found is not None:
        table = Table._from_core(_core.read_table(found[0]))
        if found[1] == "cases":
            cases = table
        else:
            evaluations = table
    if report is None and trajectory is None and found is None:
        raise _core.StudyError(f"{directory}: not a tumbledock output folder (no report.json, "
                               "trajectory.csv, cases.jsonl or evaluations.jsonl)")
    return Result(directory, report, trajectory, cases, evaluations)
