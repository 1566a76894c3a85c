"""Parameter files: round trip, and a clear ModelFileError for every kind of damage."""

import json

import pytest

from factorgraph_nl.errors import ModelFileError
from factorgraph_nl.models.paramfile import SCHEMA, checksum, params_dir, read_params, write_params


@pytest.fixture()
def written(tmp_path):
    path = tmp_path / "m.json"
    write_params(path, "verb-models", {"weights": [0.25, -1.5], "name": "follow"})
    return path


def test_round_trip(written):
    assert read_params(written, "verb-models") == {"weights": [0.25, -1.5], "name": "follow"}


def test_same_payload_same_bytes(tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    write_params(a, "k", {"x": [0.1, 0.2], "y": 3})
    write_params(b, "k", {"y": 3, "x": [0.1, 0.2]})
    assert a.read_bytes() == b.read_bytes()


def test_checksum_is_sha256_of_canonical_json():
    import hashlib

    expected = hashlib.sha256(b'{"a":[1,2],"b":"c"}').hexdigest()
    assert checksum({"b": "c", "a": [1, 2]}) == expected


def _edit(path, change):
    document = json.loads(path.read_text())
    change(document)
    path.write_text(json.dumps(document))


def test_edited_payload_fails_checksum(written):
    _edit(written, lambda d: d["payload"]["weights"].__setitem__(0, 0.26))
    with pytest.raises(ModelFileError, match="checksum") as info:
        read_params(written, "verb-models")
    assert "fgnl train" in str(info.value) and "\n" not in str(info.value)


def test_wrong_schema_and_kind(written):
    with pytest.raises(ModelFileError, match="wrong kind"):
        read_params(written, "relation-models")
    _edit(written, lambda d: d.__setitem__("schema", "factorgraph_nl/model-params@0"))
    with pytest.raises(ModelFileError, match="wrong schema"):
        read_params(written, "verb-models")


def test_truncated_and_missing_files(written, tmp_path):
    written.write_text(written.read_text()[:40])
    with pytest.raises(ModelFileError, match="not valid JSON"):
        read_params(written, "verb-models")
    with pytest.raises(ModelFileError, match="missing"):
        read_params(tmp_path / "nope.json", "verb-models")
    (tmp_path / "bin.json").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(ModelFileError):
        read_params(tmp_path / "bin.json", "verb-models")


def test_shipped_files_are_valid_and_not_pickles():
    for name, kind in [
        ("verbs.json", "verb-models"),
        ("relations.json", "relation-models"),
        ("object_rooms.json", "object-rooms"),
        ("training_report.json", "training-report"),
    ]:
        path = params_dir() / name
        assert json.loads(path.read_text())["schema"] == SCHEMA
        assert read_params(path, kind)
    assert not list(params_dir().glob("*.pkl")) and not list(params_dir().glob("*.joblib"))
