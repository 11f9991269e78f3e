"""What the Python tests share: the CLI to compare with, small studies (tests/support/studies.cpp's
shapes, short durations so that the four files together take well under a minute), and an
independent reading of cases.jsonl as the oracle of every table."""
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

EXE = os.environ.get("TUMBLEDOCK_EXE", "build/tumbledock")
SOURCE = Path(os.environ.get("TUMBLEDOCK_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def nominal_study(name="py-nominal", duration_s=60):
    """tests/support/studies.cpp's NominalSimulationStudy, shortened."""
    return {
        "schema_version": 1, "kind": "simulation", "name": name,
        "debris": {"inertia_kg_m2": [1.1, 1.1, 1.1], "spin_deg_s": [10, -10, 20]},
        "chaser": {"misalignment": {"magnitude_mm": 2, "direction_C": [1, 1, 1]}},
        "control": {"mode": "sdre", "rate_hz": 10, "sdre": {"weights": "paper"}},
        "simulation": {"duration_s": duration_s, "output_step_s": 1},
    }


def campaign_study(name="py-campaign", cases=4, duration_s=60):
    """tests/support/studies.cpp's SmallCampaignStudy."""
    return {
        "schema_version": 1, "kind": "montecarlo", "name": name, "seed": 3,
        "actuators": {"wheel_momentum_max_Nms": 1.0},
        "control": {"sdre": {"R_wheel": 150, "R_thrust": 100}},
        "simulation": {"duration_s": duration_s, "output_step_s": 10},
        "campaign": {"cases": cases, "sampling": "random", "parameters": {
            "debris_spin_deg_s": {"distribution": "uniform", "min": 0, "max": 25},
            "misalignment_mm": {"distribution": "uniform", "min": 0, "max": 4}}},
    }


def write_study(folder, document):
    path = Path(folder) / f"{document['name']}.json"
    path.write_text(json.dumps(document))
    return path


def cli(*args, check=True):
    """Runs the tumbledock executable; returns the CompletedProcess."""
    done = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"tumbledock {args} exited {done.returncode}: {done.stderr}")
    return done


# Wall-clock keys (tests/cli/report_compare.h's WithoutTimes): not results.
TIME_KEYS = {"wall_time_s", "cases_per_second", "evaluations_per_second"}


def without_times(value):
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if k not in TIME_KEYS}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def without_provenance(report):
    """report.json without what differs between two runs of the same study: its provenance (who,
    when, where) and wall-clock times."""
    return without_times({k: v for k, v in report.items() if k != "provenance"})


def flatten(record, path=""):
    """docs/python.md's column rule, written again independently: the oracle of every table."""
    cells = {}
    if isinstance(record, dict):
        for key, value in record.items():
            cells.update(flatten(value, f"{path}.{key}" if path else key))
    elif isinstance(record, list) and all(not isinstance(v, (dict, list)) for v in record):
        for i, value in enumerate(record):
            cells[f"{path}[{i}]"] = value
    else:
        cells[path] = record
    return cells


def journal_rows(path):
    return [flatten(json.loads(line)) for line in Path(path).read_text().splitlines() if line.strip()]


def assert_cell_equal(name, row, got, want):
    """A table cell against the journal's value (None/absent: NaN, -1 or "")."""
    if want is None:
        assert (isinstance(got, float) and math.isnan(got)) or got in (-1, ""), (name, row, got)
    elif isinstance(want, bool):
        assert got == int(want), (name, row, got, want)
    elif isinstance(want, (int, float)):
        assert float(got) == float(want), (name, row, got, want)  # exact: the same double
    else:
        assert got == (want if isinstance(want, str) else json.dumps(want)), (name, row, got, want)


def assert_table_equals_journal(columns, journal_path):
    """Every column of `columns` (name → sequence) equals the journal, and no column is missing."""
    rows = journal_rows(journal_path)
    names = set().union(*(r.keys() for r in rows))
    assert set(columns) == names
    for name in names:
        values = list(columns[name])
        assert len(values) == len(rows), name
        for i, r in enumerate(rows):
            assert_cell_equal(name, i, values[i], r.get(name))


@pytest.fixture(scope="module")
def campaign_dir(tmp_path_factory):
    """A small campaign run by the CLI (its folder: cases.jsonl, report.json)."""
    folder = tmp_path_factory.mktemp("campaign")
    study = write_study(folder, campaign_study())
    cli("run", study, "--out", folder / "cli", "--threads", 2, "--quiet")
    return folder / "cli"
