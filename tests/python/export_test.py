"""export: the HDF5 and CSV tables read back (h5py, csv) equal cases.jsonl; bad input is exit 2."""
import csv
import json
import math

import h5py
import pytest

import tumbledock
from conftest import assert_table_equals_journal, cli, journal_rows


def h5_columns(path, group):
    with h5py.File(path, "r") as f:
        g = f[group]
        out = {}
        for name in g.attrs["columns"]:
            d = g[name]
            out[name] = list(d.asstr()[...]) if d.attrs["type"] == "text" else list(d[...])
        return out, {n: g[n].attrs["units"] for n in g}, int(g.attrs["rows"])


def test_hdf5_export_equals_cases_jsonl(campaign_dir, tmp_path):
    out = tmp_path / "cases.h5"
    cli("export", campaign_dir, "--format", "hdf5", "--out", out, "--quiet")
    columns, units, rows = h5_columns(out, "cases")
    assert rows == 4
    assert_table_equals_journal(columns, campaign_dir / "cases.jsonl")
    assert units["metrics.peak_wheel_momentum"] == "N·m·s"
    assert units["parameters.debris_spin_deg_s"] == "deg/s"
    assert units["metrics.capture_time_s"] == "s"
    assert units["status"] == ""


def hostile_journal(folder):
    """A journal by hand: text that CSV must quote, an error case without metrics, a torn tail."""
    lines = [
        {"index": 0, "status": "ok", "message": 'a, "quoted"\nmessage',
         "parameters": {"misalignment_direction": [0.0, 0.6, 0.8]},
         "metrics": {"captured": True, "capture_time_s": 12.5, "control_steps": 10}},
        {"index": 1, "status": "error", "message": "", "parameters": {}, "metrics": None},
    ]
    path = folder / "cases.jsonl"
    path.write_text("".join(json.dumps(l) + "\n" for l in lines) + '{"index": 2, "sta')
    return path


def test_csv_quotes_and_missing_cells(tmp_path):
    journal = hostile_journal(tmp_path)
    written = tumbledock.export(tmp_path, "csv")
    assert written == str(tmp_path / "cases.csv")
    with open(written, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert len(body) == 2  # the torn last line is not a row
    parsed = {name: [r[i] for r in body] for i, name in enumerate(header)}
    want = journal_rows_without_tail(journal)
    assert parsed["message"] == [want[0]["message"], ""]
    assert parsed["metrics.captured"] == ["true", ""]
    assert parsed["metrics.capture_time_s"] == ["12.5", ""]
    assert parsed["parameters.misalignment_direction[2]"] == ["0.8", ""]


def journal_rows_without_tail(path):
    text = path.read_text()
    return [json.loads(l) for l in text.splitlines()[:-1]]


def test_hdf5_missing_cells(tmp_path):
    hostile_journal(tmp_path)
    out = tumbledock.export(tmp_path, "hdf5")
    columns, _, rows = h5_columns(out, "cases")
    assert rows == 2
    assert list(columns["metrics.captured"]) == [1, -1]
    assert columns["metrics.capture_time_s"][0] == 12.5 and math.isnan(columns["metrics.capture_time_s"][1])
    # control_steps is missing in a row: a number column (NaN), not an integer one.
    assert math.isnan(columns["metrics.control_steps"][1])


def test_bad_input_is_exit_2(tmp_path):
    done = cli("export", tmp_path, check=False)
    assert done.returncode == 2
    assert str(tmp_path) in done.stderr and "cases.jsonl" in done.stderr
    hostile_journal(tmp_path)
    done = cli("export", tmp_path, "--format", "parquet", check=False)
    assert done.returncode == 2 and "hdf5 or csv" in done.stderr
    (tmp_path / "cases.jsonl").write_text('{"index": 0}\nnot json\n{"index": 1}\n')
    done = cli("export", tmp_path, "--format", "csv", check=False)
    assert done.returncode == 2 and "line 2" in done.stderr


def test_export_replaces_a_planted_link_without_writing_through_it(tmp_path):
    hostile_journal(tmp_path)
    target = tmp_path / "victim.txt"
    target.write_text("keep me")
    (tmp_path / "cases.csv").symlink_to(target)
    tumbledock.export(tmp_path, "csv")
    assert target.read_text() == "keep me"
    assert not (tmp_path / "cases.csv").is_symlink()
