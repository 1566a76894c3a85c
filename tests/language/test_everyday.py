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
