"""Segmentation rules for reflexive objects and the "on your way" idiom."""

from __future__ import annotations

import pytest

from factorgraph_nl.language import parse_command


@pytest.mark.parametrize(
    ("command", "verb", "landmark"),
    [
        ("Get yourself to the dining room.", "go", "the dining room"),
        ("Take yourself over to the lounge.", "go", "the lounge"),
        ("Walk yourself to the kitchen.", "go", "the kitchen"),
    ],
)
def test_a_reflexive_object_leaves_one_go_clause(command, verb, landmark) -> None:
    (sdc,) = parse_command(command).sdcs
    assert sdc.verb_name == verb
    assert sdc.relation_name == "to"
    assert sdc.landmark_text == landmark


def test_on_your_way_names_no_landmark() -> None:
    sdcs = parse_command("Avoid Maria on your way to the copy room.").sdcs
    assert [s.landmark_text for s in sdcs] == ["maria", "the copy room"]
    assert sdcs[0].verb_name == "avoid"
    assert sdcs[1].relation_name == "to"


def test_a_real_object_is_still_brought() -> None:
    (sdc, destination) = parse_command("Get the visitor to the lobby.").sdcs
    assert sdc.verb_name == "bring" and sdc.landmark_text == "the visitor"
    assert destination.landmark_text == "the lobby"
