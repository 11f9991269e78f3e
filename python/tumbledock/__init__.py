"""tumbledock from Python: the library the `tumbledock` executable runs (docs/python.md).

    import tumbledock
    result = tumbledock.run("studies/paper-nominal.json")
    result.report["result"]["peak_wheel_momentum"], result.trajectory["t"]

Study.load / Study.from_dict check a study exactly as `tumbledock validate` does (StudyError
carries every issue's JSON pointer); run() runs it as `tumbledock run` does and returns its
outputs; evaluate() runs a batch of parameter points on the engine's threads; read() opens an
output folder; export() writes its table as HDF5 or CSV.
"""
import os
import tempfile

from . import _tumbledock as _core
from ._results import Result, Table, read_folder
from ._tumbledock import Study, StudyError

__all__ = ["Study", "StudyError", "Result", "Table", "run", "read", "evaluate", "export",
           "have_hdf5"]

have_hdf5 = _core.have_hdf5


def _as_study(study):
    """A Study, a dict (checked as a study) or a path of a study file."""
    if isinstance(study, Study):
        return study
    if isinstance(study, dict):
        return Study.from_dict(study)
    return Study.load(study)


def _threads(threads):
    return 0 if threads is None else int(threads)


def run(study, out=None, threads=None, progress=None, *, resume=False, force=False):
    """Runs a study (Study, dict or path) and returns its Result.

    out: the output folder, claimed as `tumbledock run --out` claims it; None runs into a
    temporary folder that is removed once its outputs are read (Result.directory is then None).
    threads: engine threads (None: all cores). progress: None (silent), True (the CLI's progress
    lines on stderr) or a callable given one dict per event {unit, done, total, not_ok, detail,
    note} (feasibility studies report their parts only with True). resume, force: as the CLI's.
    """
    s = _as_study(study)
    callback = progress if callable(progress) else None
    quiet = progress is not True
    if out is not None:
        code = _core.run_into(s, os.fspath(out), _threads(threads), callback, resume, force, quiet)
        result = read_folder(out)
        result.exit_code = code
        return result
    with tempfile.TemporaryDirectory(prefix="tumbledock-") as folder:
        code = _core.run_into(s, folder, _threads(threads), callback, False, False, quiet)
        result = read_folder(folder)
    result.directory = None
    result.exit_code = code
    return result


def read(directory):
    """The Result of an output folder (a finished run, a committed report, a stopped campaign)."""
    return read_folder(os.fspath(directory))


def evaluate(study, points, threads=None):
    """The records of a batch of parameter points, as a Table (a campaign's case columns).

    points: {case parameter: array}, n numbers per scalar parameter ("debris_spin_deg_s") and
    n × 3 per direction or vector ("misalignment_direction"); point i is case i. The study gives
    the base simulation each point is applied to. Runs on the engine's threads (None: all
    cores) with the GIL released; the numbers do not depend on the thread count.
    """
    return Table._from_core(_core.evaluate(_as_study(study), dict(points), threads))


def export(directory, format="hdf5", out=None):
    """Writes the folder's cases or evaluations as one HDF5 or CSV file (as `tumbledock export`);
    returns the file's path."""
    return _core.export_table(os.fspath(directory), format, "" if out is None else os.fspath(out))["path"]
