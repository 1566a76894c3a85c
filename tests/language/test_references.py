"""Pronouns and deixis resolved against the people the robot sees."""

from __future__ import annotations

import pytest

from factorgraph_nl.errors import UnknownNameError
from factorgraph_nl.language.parser import parse_command
from factorgraph_nl.language.references import Sighting, resolve_reference


def _landmark_clause(text: str, index: int = 0):
    return [s for s in parse_command(text).sdcs if s.landmark is not None][index]


def test_pronoun_with_an_earlier_person_is_that_person() -> None:
    clause = _landmark_clause("Find the courier and follow her.", 1)
    people = {"ann": Sighting(True, 1.0), "bo": Sighting(True, 9.0)}
    assert resolve_reference(clause, people) == "the courier"


def test_pronoun_alone_is_the_only_visible_person_then_the_nearest() -> None:
    clause = _landmark_clause("Follow her.")
    assert resolve_reference(clause, {"ann": Sighting(True, 8.0), "bo": Sighting(False, 1.0)}) == (
        "ann"
    )
    assert resolve_reference(clause, {"ann": Sighting(True, 8.0), "bo": Sighting(True, 2.0)}) == (
        "bo"
    )


def test_equally_near_people_are_ambiguous_and_listed() -> None:
    clause = _landmark_clause("Follow them.")
    with pytest.raises(UnknownNameError) as caught:
        resolve_reference(clause, {"ann": Sighting(True, 3.0), "bo": Sighting(True, 3.2)})
    assert "ann, bo" in str(caught.value) and "fix:" in str(caught.value)


def test_nobody_in_view_is_the_only_person_or_refused_among_several() -> None:
    clause = _landmark_clause("Follow him.")
    assert resolve_reference(clause, {"ann": Sighting(False, 3.0)}) == "ann"
    with pytest.raises(UnknownNameError, match="refers to nobody") as caught:
        resolve_reference(clause, {"ann": Sighting(False, 3.0), "bo": Sighting(False, 5.0)})
    assert "ann, bo" in str(caught.value)


def test_the_speaker_is_never_the_pronoun() -> None:
    clause = _landmark_clause("Follow her.")
    people = {"me": Sighting(True, 1.0, speaker=True), "ann": Sighting(True, 6.0)}
    assert resolve_reference(clause, people) == "ann"


def test_here_is_the_speaker_or_the_robot_and_there_the_last_place() -> None:
    here = _landmark_clause("Wait here.")
    assert resolve_reference(here, {"ann": Sighting(True, 2.0, speaker=True)}) == "me"
    assert resolve_reference(here, {"ann": Sighting(True, 2.0)}) == "you"
    there = _landmark_clause("Go to the kitchen and wait there.", 1)
    assert resolve_reference(there, {}) == "the kitchen"
    with pytest.raises(UnknownNameError, match="no place named before it"):
        resolve_reference(_landmark_clause("Go there."), {})


def test_a_plain_landmark_is_kept() -> None:
    assert resolve_reference(_landmark_clause("Go to the kitchen."), {}) is None
