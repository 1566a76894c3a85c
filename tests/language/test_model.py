"""The shipped model: sidecar checks on load, deterministic training, reproducible corpus."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from factorgraph_nl.errors import ModelFileError
from factorgraph_nl.fileio.shared_data import shared_data_dir
from factorgraph_nl.language import parse_command
from factorgraph_nl.language.model import (
    MODEL_NAME,
    SIDECAR_NAME,
    SIDECAR_SCHEMA,
    default_model_dir,
    load_tagger,
    sha256_of,
)
from factorgraph_nl.language.training import build_corpus, train

SHIPPED = default_model_dir()


def _copy(tmp_path: Path) -> Path:
    folder = tmp_path / "model"
    folder.mkdir()
    for name in (MODEL_NAME, SIDECAR_NAME):
        shutil.copy(SHIPPED / name, folder / name)
    return folder


def test_shipped_sidecar_matches_the_model() -> None:
    meta = json.loads((SHIPPED / SIDECAR_NAME).read_text())
    assert meta["schema"] == SIDECAR_SCHEMA
    assert meta["sha256"] == sha256_of(SHIPPED / MODEL_NAME)
    assert meta["training"]["commands"] >= 1000
    assert (SHIPPED / MODEL_NAME).read_bytes()[:4] == b"lCRF"  # CRFsuite's own format


def test_corrupt_model_is_refused_with_the_fix(tmp_path: Path) -> None:
    folder = _copy(tmp_path)
    data = bytearray((folder / MODEL_NAME).read_bytes())
    data[len(data) // 2] ^= 0xFF
    (folder / MODEL_NAME).write_bytes(bytes(data))
    with pytest.raises(ModelFileError) as info:
        parse_command("go to the kitchen", model_dir=folder)
    message = str(info.value)
    assert "checksum" in message and "run fgnl train --only language" in message
    assert "\n" not in message


@pytest.mark.parametrize(
    ("key", "value", "words"),
    [
        ("schema", "other@9", "schema"),
        ("feature_version", -1, "feature version"),
        ("feature_fingerprint", "0" * 64, "other lexicons"),
    ],
)
def test_wrong_sidecar_is_refused(tmp_path: Path, key: str, value: object, words: str) -> None:
    folder = _copy(tmp_path)
    meta = json.loads((folder / SIDECAR_NAME).read_text())
    meta[key] = value
    (folder / SIDECAR_NAME).write_text(json.dumps(meta))
    with pytest.raises(ModelFileError, match=words):
        load_tagger(folder)


def test_missing_and_unreadable_files_are_refused(tmp_path: Path) -> None:
    folder = _copy(tmp_path)
    (folder / SIDECAR_NAME).write_text("{not json")
    with pytest.raises(ModelFileError, match="unreadable"):
        load_tagger(folder)
    (folder / MODEL_NAME).unlink()
    with pytest.raises(ModelFileError, match="missing"):
        load_tagger(folder)


def test_training_is_byte_deterministic_and_reproduces_the_shipped_model(tmp_path: Path) -> None:
    first = train(tmp_path / "a")
    second = train(tmp_path / "b")
    assert first.read_bytes() == second.read_bytes()
    assert sha256_of(first) == sha256_of(SHIPPED / MODEL_NAME)


def test_grammar_corpus_regenerates_identically(tmp_path: Path) -> None:
    (tmp_path / "corpus").mkdir()
    build_corpus(tmp_path, huric_root=tmp_path / "absent")
    for name in ("generated_train.txt", "generated_test.txt"):
        assert (tmp_path / "corpus" / name).read_text() == (SHIPPED / "corpus" / name).read_text()


def test_huric_corpus_regenerates_identically(tmp_path: Path) -> None:
    data = shared_data_dir("huric/en")
    if data is None:
        pytest.skip("HuRIC is not in ../shared")
    root = data / "huric"
    (tmp_path / "corpus").mkdir()
    build_corpus(tmp_path, huric_root=root)
    for name in ("huric_train.txt", "huric_test.txt"):
        assert (tmp_path / "corpus" / name).read_text() == (SHIPPED / "corpus" / name).read_text()
