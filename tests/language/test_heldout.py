"""Held-out accuracy against hand (and grammar) annotation; the split is honest."""

from __future__ import annotations

from functools import lru_cache

from factorgraph_nl.language.evaluation import field_accuracy
from factorgraph_nl.language.grammar import _NAMES, _PLACES
from factorgraph_nl.language.training import TEST_FILES, TRAIN_FILES, load_split


@lru_cache(maxsize=1)
def _heldout():
    return field_accuracy(load_split(TEST_FILES))


def test_heldout_exact_sdc_accuracy_at_least_090() -> None:
    result = _heldout()
    assert result["sdcs"] >= 800
    assert result["exact_sdc"] >= 0.90, result["failures"][:10]
    assert result["exact_command"] >= 0.85


def test_heldout_per_field_accuracy_at_least_092() -> None:
    for field, accuracy in _heldout()["fields"].items():
        assert accuracy >= 0.92, field


def test_handwritten_heldout_alone_at_least_090() -> None:
    assert field_accuracy(load_split(("handwritten_test.txt",)))["exact_sdc"] >= 0.90


def test_no_heldout_command_is_trained_on() -> None:
    train = {c.text.lower() for c in load_split(TRAIN_FILES)}
    test = [c.text.lower() for c in load_split(TEST_FILES)]
    assert len(test) >= 300
    assert not [t for t in test if t in train]


def test_heldout_vocabulary_is_unseen_in_training() -> None:
    train_words = {t.lower for c in load_split(TRAIN_FILES) for t in c.tokens}
    test_names, test_places = _NAMES[1], _PLACES[1]
    assert not {n.lower() for n in test_names} & train_words
    unseen = [p for p in test_places if not set(p.split()) <= train_words]
    assert len(unseen) >= len(test_places) // 2


def test_corpus_is_large_and_varied() -> None:
    train = load_split(TRAIN_FILES)
    assert len(train) >= 1000
    hand = load_split(("handwritten_train.txt", "handwritten_test.txt"))
    assert len(hand) >= 400
    verbs = {
        t.lower for c in train for t, tag in zip(c.tokens, c.tags, strict=True) if tag == "B-V"
    }
    assert len(verbs) >= 60
