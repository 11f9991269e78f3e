"""run() and read(): the Python result is the CLI's report.json, trajectory and cases."""
import csv
import json

import numpy as np
import pytest

import tumbledock
from conftest import (SOURCE, assert_table_equals_journal, campaign_study, cli, nominal_study,
                      without_provenance, write_study)


@pytest.fixture(scope="module")
def nominal(tmp_path_factory):
    folder = tmp_path_factory.mktemp("nominal")
    study = write_study(folder, nominal_study())
    cli("run", study, "--out", folder / "cli", "--quiet")
    return study, folder


def read_csv_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: [float(r[i]) for r in rows[1:]] for i, name in enumerate(rows[0])}


def test_nominal_equals_cli(nominal):
    study, folder = nominal
    cli_report = tumbledock.read(folder / "cli").report
    result = tumbledock.run(study, out=folder / "py")
    assert result.exit_code == 0
    assert without_provenance(result.report) == without_provenance(cli_report)
    assert result.report["kind"] == "simulation"
    trajectory = read_csv_columns(folder / "cli" / "trajectory.csv")
    assert list(result.trajectory) == list(trajectory)
    for name, values in trajectory.items():
        assert result.trajectory[name].dtype == np.float64
        np.testing.assert_array_equal(result.trajectory[name], values, err_msg=name)


def test_run_without_out_keeps_nothing(nominal):
    study, folder = nominal
    result = tumbledock.run(tumbledock.Study.load(study))
    assert result.directory is None
    assert without_provenance(result.report) == \
        without_provenance(tumbledock.read(folder / "cli").report)


def test_campaign_equals_cli(campaign_dir, tmp_path):
    events = []
    result = tumbledock.run(campaign_study(), out=tmp_path / "py", threads=2,
                            progress=events.append)
    assert without_provenance(result.report) == \
        without_provenance(tumbledock.read(campaign_dir).report)
    assert_table_equals_journal(result.cases, campaign_dir / "cases.jsonl")
    assert result.cases["index"].dtype == np.int64
    assert result.cases.units["metrics.peak_wheel_momentum"] == "N·m·s"
    assert [e["done"] for e in events if e["unit"] == "cases"][-1] == 4


def test_read_refuses_a_folder_without_outputs(tmp_path):
    with pytest.raises(tumbledock.StudyError):
        tumbledock.read(tmp_path)


def test_claimed_folder_is_refused_as_the_cli_refuses_it(tmp_path):
    (tmp_path / "someone-else.txt").write_text("not ours")
    with pytest.raises(tumbledock.StudyError) as caught:
        tumbledock.run(nominal_study(duration_s=5), out=tmp_path)
    assert str(tmp_path) in str(caught.value)


def test_read_committed_reports():
    folder = SOURCE / "reports" / "paper-spherical-montecarlo"
    result = tumbledock.read(folder)
    assert result.report == json.loads((folder / "report.json").read_text())
    assert_table_equals_journal(result.cases, folder / "cases.jsonl")
    assert result.trajectory is None and result.evaluations is None
    # A search kind: its evaluations.jsonl.
    folder = SOURCE / "reports" / "worstcase-spherical"
    result = tumbledock.read(folder)
    assert result.kind == "worstcase" and result.cases is None
    assert_table_equals_journal(result.evaluations, folder / "evaluations.jsonl")


def test_an_exception_in_the_progress_callback_reaches_the_caller(tmp_path):
    def fail(event):
        raise ZeroDivisionError("from the callback")

    for document in (nominal_study(duration_s=5), campaign_study(cases=2, duration_s=10)):
        with pytest.raises(ZeroDivisionError):
            tumbledock.run(document, progress=fail, threads=2)
