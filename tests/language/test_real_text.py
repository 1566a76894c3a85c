"""Real text: all 656 English HuRIC commands and all SAIL instructions (skipped if absent)."""

from __future__ import annotations

from functools import lru_cache

import pytest

from factorgraph_nl.fileio.shared_data import shared_data_dir
from factorgraph_nl.language import huric, parse_command
from factorgraph_nl.language.evaluation import run_texts, sail_sentences
from factorgraph_nl.language.training import load_split


@lru_cache(maxsize=1)
def _huric() -> list[huric.HuricCommand]:
    shared = shared_data_dir("huric/en")
    if shared is None:
        pytest.skip("HuRIC is not in ../shared")
    return huric.read_huric(shared / "huric")


def test_all_huric_commands_parse_or_raise_the_documented_error() -> None:
    commands = _huric()
    assert len(commands) == 656
    result = run_texts([c.sentence for c in commands])  # anything but LanguageError escapes
    assert result["parsed"] >= 600


def test_huric_agreement_on_held_out_subsets_at_least_080() -> None:
    trained = {c.text.lower().strip() for c in load_split(("huric_train.txt",))}
    held = [
        c
        for c in _huric()
        if c.subset in huric.HELD_OUT_SUBSETS and c.sentence.lower().strip() not in trained
    ]
    assert held and not {c.sentence.lower().strip() for c in held} & trained
    counts = huric.agreement(held, parse_command)
    for frame in ("Motion", "Cotheme", "Bringing"):
        row = counts[frame]
        assert row["frames"] >= 20
        assert row["both"] / row["frames"] >= 0.80, (frame, row)
    total = sum(r["frames"] for r in counts.values())
    assert sum(r["both"] for r in counts.values()) / total >= 0.80


def test_all_sail_sentences_run_without_crashing() -> None:
    shared = shared_data_dir("sail-macmahon")
    if shared is None:
        pytest.skip("SAIL is not in ../shared")
    sentences = sail_sentences(shared / "sail-macmahon")
    result = run_texts(sentences)
    assert result["texts"] == 3943
    assert result["parsed"] + result["errors"] == result["texts"]
