"""The tag repairs and clause rules for everyday phrasing, one behaviour each."""

from __future__ import annotations

import pytest

from factorgraph_nl.language.parser import parse_command


def _json(text: str) -> list[tuple]:
    return [
        (s.verb_lemma, s.verb_name, s.relation_name, s.landmark_text)
        for s in parse_command(text).sdcs
    ]


def test_a_time_after_at_is_not_a_place() -> None:
    assert _json("Follow Kwame to the workshop at 3pm.") == [
        ("follow", "follow", None, "kwame"),
        (None, None, "to", "the workshop"),
    ]


def test_a_bare_place_after_at_is_a_landmark() -> None:
    assert _json("Turn left at corridor.")[-1] == (None, None, "at", "corridor")


def test_ellipsis_carries_a_motion_verb_but_not_meet() -> None:
    assert _json("Walk to the pantry and then the copy room.")[1] == (
        "walk",
        "go",
        "to",
        "the copy room",
    )
    # "meet X at L": the place clause belongs to the meeting, no verb is carried over
    assert _json("Meet the nurse at the kitchen.")[1] == (None, None, "at", "the kitchen")


@pytest.mark.parametrize("text", ["Come back.", "Go back.", "Return."])
def test_coming_back_with_no_destination_is_return(text: str) -> None:
    assert _json(text) == [("return", "return", None, None)]


def test_return_to_a_place_is_going_there() -> None:
    assert _json("Return to the dock.") == [("return", "go", "to", "the dock")]


def test_particle_verb_away_from_a_place_is_go_away_from() -> None:
    assert _json("Get away from the elevators.") == [("get", "go", "away from", "the elevators")]
    assert _json("Get away from that man.")[0][1] == "avoid"


def test_there_refers_to_the_last_place_and_here_to_here() -> None:
    sdcs = parse_command("Go to the kitchen and wait there for Alice.").sdcs
    assert sdcs[1].landmark_refers_to == "the kitchen"
    assert parse_command("Wait here.").sdcs[0].landmark_refers_to == "here"


def test_clothing_stays_in_the_person_landmark() -> None:
    assert _json("Please follow the woman in the red shirt.") == [
        ("follow", "follow", None, "the woman in the red shirt")
    ]
    # a place after "in" is still its own clause
    assert _json("Follow the woman in the kitchen.")[1] == (None, None, "in", "the kitchen")


def test_quotes_are_trimmed_and_spans_kept() -> None:
    text = "Go to the “kitchen”."
    sdc = parse_command(text).sdcs[0]
    assert sdc.landmark_text == "the kitchen"
    assert text[sdc.landmark.start : sdc.landmark.end] == "the “kitchen"
