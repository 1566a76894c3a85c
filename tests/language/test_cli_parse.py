"""``fgnl parse`` and ``fgnl train`` from the command line (docs/formats.md)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from factorgraph_nl._cli.train import TRAINERS
from factorgraph_nl.cli import main
from factorgraph_nl.language.model import MODEL_NAME, SIDECAR_NAME, default_model_dir


def test_parse_json_shape(capsys) -> None:
    assert main(["parse", "Meet the person at the kitchen", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data == {
        "command": "Meet the person at the kitchen",
        "sdcs": [
            {"figure": "you", "verb": "meet", "relation": None, "landmark": "the person"},
            {"figure": "you", "verb": None, "relation": "at", "landmark": "the kitchen"},
        ],
    }


def test_parse_joins_unquoted_words(capsys) -> None:
    assert main(["parse", "--json", "go", "to", "the", "lab"]) == 0
    assert json.loads(capsys.readouterr().out)["command"] == "go to the lab"


def test_parse_table(capsys) -> None:
    assert main(["parse", "Escort the visitor to the lobby, then follow him"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].split() == ["#", "figure", "verb", "relation", "landmark"]
    assert "escort (bring)" in out
    assert "him -> the visitor" in out


@pytest.mark.parametrize("text", ["", "?!?!", "the kitchen please"])
def test_parse_bad_input_exit_2_one_line(capsys, text: str) -> None:
    assert main(["parse", text]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("fgnl: error:") and "fix:" in lines[0]


def test_train_only_language_to_a_folder(tmp_path: Path, capsys) -> None:
    assert "language" in TRAINERS
    assert main(["train", "--only", "language", "--out-dir", str(tmp_path)]) == 0
    assert "language: wrote" in capsys.readouterr().out
    shipped = default_model_dir()
    assert (tmp_path / MODEL_NAME).read_bytes() == (shipped / MODEL_NAME).read_bytes()
    assert (
        json.loads((tmp_path / SIDECAR_NAME).read_text())["sha256"]
        == json.loads((shipped / SIDECAR_NAME).read_text())["sha256"]
    )


def test_train_unknown_part_exit_2(capsys) -> None:
    assert main(["train", "--only", "nonsense"]) == 2
    err = capsys.readouterr().err
    assert "nonsense" in err and "language" in err


def test_parse_table_marks_negation(capsys) -> None:
    assert main(["parse", "Don't follow the nurse"]) == 0
    assert "NOT follow" in capsys.readouterr().out
