"""Lemmas, the verb-synonym table of the issue, relation names (expected values by hand)."""

from __future__ import annotations

import pytest

from factorgraph_nl.language.lexicon import normalise_verb
from factorgraph_nl.language.spelling import normalise_relation
from factorgraph_nl.language.tokens import lemmatise, tokenise


@pytest.mark.parametrize(
    ("form", "lemma"),
    [
        ("escorting", "escort"),
        ("followed", "follow"),
        ("goes", "go"),
        ("went", "go"),
        ("brought", "bring"),
        ("moving", "move"),
        ("stopped", "stop"),
        ("carried", "carry"),
        ("chasing", "chase"),
        ("led", "lead"),
        ("met", "meet"),
        ("heading", "head"),
        ("dodges", "dodge"),
        ("proceeds", "proceed"),
        ("Trailing", "trail"),
        ("kept", "keep"),
    ],
)
def test_lemmatiser(form: str, lemma: str) -> None:
    assert lemmatise(form) == lemma


# The table: synonyms map to the five modelled verbs where the meaning is the same.
SYNONYMS = {
    "go": ["walk", "head", "move", "proceed", "drive", "go"],
    "follow": ["trail", "tail", "chase", "follow"],
    "bring": ["escort", "take", "lead", "bring"],
    "avoid": ["stay away from", "keep clear of", "avoid"],
    "meet": ["find", "join", "catch up with", "meet"],
}


@pytest.mark.parametrize(("name", "lemma"), [(n, v) for n, vs in SYNONYMS.items() for v in vs])
def test_synonyms_map_to_modelled_verbs(name: str, lemma: str) -> None:
    assert normalise_verb(lemma) == name


@pytest.mark.parametrize("lemma", ["wave", "clean", "open", "turn", "wait", "frobnicate"])
def test_unmodelled_verb_is_kept_as_written(lemma: str) -> None:
    assert normalise_verb(lemma) == lemma


def test_walk_with_an_object_is_bring_and_come_with_a_person_is_follow() -> None:
    assert normalise_verb("walk", direct_object=True) == "bring"
    assert normalise_verb("walk") == "go"
    assert normalise_verb("come", with_person=True) == "follow"


@pytest.mark.parametrize(
    ("phrase", "name"),
    [
        ("to", "to"),
        ("Toward", "towards"),
        ("away  from", "away from"),
        ("beside", "next to"),
        ("on the left of", "to the left of"),
        ("in front of", "in front of"),
        ("acorss", "across"),
    ],
)
def test_relation_names(phrase: str, name: str) -> None:
    assert normalise_relation(phrase) == name


def test_tokens_keep_spans_and_room_numbers() -> None:
    text = "Take me to 32-331, then room 214."
    tokens = tokenise(text)
    assert [t.text for t in tokens] == [
        "Take",
        "me",
        "to",
        "32-331",
        ",",
        "then",
        "room",
        "214",
        ".",
    ]
    assert all(text[t.start : t.end] == t.text for t in tokens)
