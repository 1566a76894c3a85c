"""The everyday-commands test set: held out, honest, and scored exactly."""

from __future__ import annotations

from functools import lru_cache

from factorgraph_nl.language.expected import EVERYDAY_TEST_FILE, read_expected, score_expected
from factorgraph_nl.language.model import default_model_dir
from factorgraph_nl.language.training import TRAIN_FILES, load_split

CATEGORIES = {
    "ellipsis",
    "pronouns",
    "typos",
    "new_verbs",
    "serial_particle",
    "described_people",
    "route",
    "quotes",
}


@lru_cache(maxsize=1)
def _commands():
    return read_expected(default_model_dir() / EVERYDAY_TEST_FILE)


def test_everyday_set_is_large_and_covers_every_category() -> None:
    commands = _commands()
    assert len(commands) >= 150
    counts = {c: sum(x.category == c for x in commands) for c in CATEGORIES}
    assert set(x.category for x in commands) == CATEGORIES
    assert min(counts.values()) >= 18, counts
    assert all(x.sdcs for x in commands)


def test_no_everyday_command_is_trained_on() -> None:
    train = {c.text.lower().strip() for c in load_split(TRAIN_FILES)}
    assert not [c.text for c in _commands() if c.text.lower().strip() in train]


def test_everyday_sets_score_at_least_090_exact_sdc() -> None:
    first = score_expected(_commands())
    fresh = score_expected(read_expected(default_model_dir() / "everyday_fresh_test.txt"))
    assert first["exact_sdc"] >= 0.90, first["failures"][:5]
    assert fresh["exact_sdc"] >= 0.90, fresh["failures"][:5]
    assert min(c["exact_sdc"] for c in first["categories"].values()) >= 0.85


def test_expected_file_errors_name_the_line(tmp_path) -> None:
    import pytest

    from factorgraph_nl.errors import LanguageError

    bad = tmp_path / "bad.txt"
    bad.write_text("Go to the lab.\n  = go | to\n", encoding="utf-8")
    with pytest.raises(LanguageError, match=r"bad\.txt:2"):
        read_expected(bad)
