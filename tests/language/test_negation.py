"""Negated clauses are flagged by the parser and refused by the planner, never obeyed."""

from __future__ import annotations

import pytest

from factorgraph_nl.control import build_graph
from factorgraph_nl.errors import LanguageError
from factorgraph_nl.language import parse_command
from factorgraph_nl.testing import corridor_world


def _negated(text: str) -> list[bool]:
    return [s.negated for s in parse_command(text).sdcs]


@pytest.mark.parametrize(
    ("text", "flags"),
    [
        ("Don't follow the person.", [True]),
        ("Please do not go to the kitchen.", [True]),
        ("Never follow the nurse.", [True]),
        # The tagger leaves the second verb out here; the negator still negates the clause.
        ("Go to the kitchen and don't go through the lobby.", [False, True]),
        ("Go to the kitchen but not through the lobby.", [False, True]),
        ("Go to the kitchen without going through the lobby.", [False, True]),
        # A negator the tagger took for the verb.
        ("Follow the nurse, not the doctor.", [False, True]),
    ],
)
def test_negators_negate_the_clause_after_them(text, flags) -> None:
    assert _negated(text) == flags


@pytest.mark.parametrize(
    "text",
    [
        "No, go to the kitchen.",
        "Go to the kitchen without stopping.",
        "Go to the kitchen without delay, then go to the lounge.",
        "Follow the nurse to the kitchen.",
    ],
)
def test_words_that_only_look_negative_do_not(text) -> None:
    assert not any(_negated(text))


@pytest.mark.parametrize(
    "text", ["Don't follow the person.", "Go to the kitchen but not through the lobby."]
)
def test_a_negated_clause_is_refused_not_planned_positively(text) -> None:
    with pytest.raises(LanguageError, match=r"negated clause cannot be planned.*fix: say what"):
        build_graph(
            parse_command(text), corridor_world(), history=[2.0, 1.0], people={"person": [[5, 1]]}
        )
