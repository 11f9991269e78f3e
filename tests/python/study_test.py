"""Study.load / from_dict / resolved and StudyError: the CLI's own reader seen from Python."""
import json

import pytest

import tumbledock
from conftest import SOURCE, cli, nominal_study


def test_resolved_equals_validate_print():
    path = SOURCE / "studies" / "paper-nominal.json"
    study = tumbledock.Study.load(path)
    assert study.kind == "simulation"
    printed = json.loads(cli("validate", path, "--print").stdout)
    assert study.resolved() == printed
    # Every default filled in: a key the file does not give is there.
    assert "rate_hz" in study.resolved()["control"]


def test_from_dict_is_load():
    document = nominal_study()
    assert tumbledock.Study.from_dict(document).resolved() == \
        tumbledock.Study.from_dict(json.loads(json.dumps(document))).resolved()
    assert tumbledock.Study.from_dict(document).name == "py-nominal"


def test_bad_study_raises_study_error_with_pointer():
    document = nominal_study()
    document["simulation"]["duration_s"] = -5
    document["control"]["rate_hz"] = "fast"
    with pytest.raises(tumbledock.StudyError) as caught:
        tumbledock.Study.from_dict(document)
    pointers = {i["pointer"] for i in caught.value.issues}
    assert {"/simulation/duration_s", "/control/rate_hz"} <= pointers, caught.value.issues
    assert caught.value.pointer in pointers
    assert "/simulation/duration_s" in str(caught.value)
    assert isinstance(caught.value, ValueError)


def test_missing_file_names_it(tmp_path):
    missing = tmp_path / "nothing.json"
    with pytest.raises(tumbledock.StudyError) as caught:
        tumbledock.Study.load(missing)
    assert str(missing) in str(caught.value)


def test_non_json_value_is_a_type_error():
    document = nominal_study()
    document["description"] = object()
    with pytest.raises(TypeError):
        tumbledock.Study.from_dict(document)
