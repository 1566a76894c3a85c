"""Landmark phrases on the Willow map: which place or object scores highest.

The expected grounding of each phrase is written by hand from willow.places.yaml (which
place is which room, what stands where), not from the landmark model.
"""

from __future__ import annotations

import pytest

from factorgraph_nl.graph.structure import world_entities
from factorgraph_nl.models.landmarks import EXACT, UNMATCHED, score_entities

# phrase -> the entities a person would accept as its grounding (the first is the intended one)
EXPECTED = {
    "the break room": {"kitchen"},
    "the kitchenette": {"kitchen"},
    "the pantry": {"kitchen"},
    "the cafeteria": {"kitchen"},
    "the kitchen": {"kitchen"},
    "the restroom": {"men's restroom", "women's restroom"},
    "the bathroom": {"men's restroom", "women's restroom"},
    "the restrooms": {"men's restroom", "women's restroom"},
    "the ladies' room": {"women's restroom"},
    "the men's room": {"men's restroom"},
    "the copier": {"copier 1"},
    "the photocopier": {"copier 1"},
    "the copy room": {"copy room"},
    "the mail room": {"copy room"},
    "the printer": {"printer 1"},
    "the fridge": {"refrigerator 1"},
    "the refrigerator": {"refrigerator 1"},
    "the microwave": {"microwave 1"},
    "the coffee maker": {"coffee machine 1"},
    "the sofa": {"couch 1", "couch 2", "couch 3"},
    "the tv": {"tv 1"},
    "the television": {"tv 1"},
    "the lounge": {"lounge"},
    "the living room": {"lounge"},
    "the common room": {"lounge"},
    "the meeting room": {"conference room"},
    "the conference room": {"conference room"},
    "the lobby": {"lobby"},
    "the reception": {"lobby"},
    "the elevators": {"elevators", "elevator 1", "elevator 2"},
    "the lift": {"elevators", "elevator 1", "elevator 2"},
    "the lab": {"robot lab"},
    "the library": {"library"},
    "the hallway": {"north hallway"},
    "the water fountain": {"water fountain 1"},
    "the vending machine": {"vending machine 1"},
    "the whiteboard": {"whiteboard 1", "whiteboard 2"},
    "the toilet": {"toilet 1", "toilet 2", "women's restroom"},
    "the seminar room": {"seminar room"},
    "the cubicles": {"cubicles"},
}


@pytest.fixture(scope="module")
def entities():
    from factorgraph_nl.world import load_world

    return world_entities(load_world("willow"))


def _top(entities, phrase: str) -> tuple[set[str], float]:
    scores = score_entities("landmark", phrase, entities)
    best = float(scores.max())
    return {e.label for e, s in zip(entities, scores, strict=True) if s == best}, best


@pytest.mark.parametrize("phrase", sorted(EXPECTED))
def test_phrase_grounds_what_a_person_would_pick(entities, phrase: str) -> None:
    top, best = _top(entities, phrase)
    assert top <= EXPECTED[phrase], (phrase, top)
    assert best > UNMATCHED


def test_the_break_room_and_the_restroom_are_exact_alias_matches(entities) -> None:
    assert _top(entities, "the break room") == ({"kitchen"}, EXACT)
    assert _top(entities, "the restroom") == ({"men's restroom"}, EXACT)  # its alias


def test_the_kitchen_keeps_restrooms_with_sinks_out(entities) -> None:
    # A place whose name says it is a restroom is not a kitchen, whatever is in it.
    values = score_entities("landmark", "the kitchen", entities)
    scores = dict(zip([e.label for e in entities], values, strict=True))
    assert scores["men's restroom"] == UNMATCHED
    assert scores["kitchen"] == EXACT


def test_an_unknown_phrase_is_the_floor_everywhere(entities) -> None:
    scores = score_entities("landmark", "the zoo", entities)
    assert (scores == UNMATCHED).all()
