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


@pytest.mark.parametrize(
    ("command", "relation", "landmark"),
    [
        ("Leave the kitchen.", "out of", "the kitchen"),
        ("Exit the lounge.", "out of", "the lounge"),
        ("Enter the copy room.", "into", "the copy room"),
        ("Cross the lobby.", "through", "the lobby"),
        ("Get out of the kitchen.", "out of", "the kitchen"),
    ],
)
def test_a_verb_that_names_its_path_is_go_with_that_relation(command, relation, landmark) -> None:
    (sdc,) = parse_command(command).sdcs
    assert sdc.verb_name == "go"
    assert sdc.relation_name == relation and sdc.landmark_text == landmark
    assert sdc.to_json()["relation"] == relation  # what the trace (and the judge) read


def test_a_written_relation_wins_over_the_one_a_verb_implies() -> None:
    first, second = parse_command("Leave the kitchen through the lobby.").sdcs
    assert (first.verb_name, first.relation_name) == ("go", "out of")
    assert (second.relation_name, second.landmark_text) == ("through", "the lobby")
    exit_to = parse_command("Exit to the lobby.").sdcs[0]
    assert (exit_to.verb_name, exit_to.relation_name) == ("go", "to")
    # "pass me the remote" hands something over: no path is read into it
    assert parse_command("Can you pass me the remote?").sdcs[0].relation_name is None


@pytest.mark.parametrize(
    "command",
    [
        "Avoid Kim while going to the lounge.",
        "Keep clear of the visitor while you go to the kitchen.",
        "Stay away from Bob as you head to the kitchen.",
    ],
)
def test_while_going_is_the_avoid_clauses_destination(command) -> None:
    avoid, destination = parse_command(command).sdcs
    assert avoid.verb_name == "avoid"
    assert destination.verb is None and destination.relation_name == "to"


def test_a_second_task_after_avoid_keeps_its_verb() -> None:
    avoid, go = parse_command("Avoid the nurse and go to the lab.").sdcs
    assert avoid.verb_name == "avoid" and go.verb_name == "go"
