"""Regressions from the evaluation (docs/evaluation.md): landmarks that grounded to the wrong thing.

Each expected grounding is written by hand from the shipped places files
(willow.places.yaml, aws-small-house.places.yaml) and the scenario's people:

- "the women's restroom" is the place of that name, never the men's restroom (same head noun);
- "room 32-331" is office 32-331, never 32-333 (which shares the number's "32");
- "the guest" is the person named guest, never the study (alias "guest room");
- "the seminar room" is the seminar room even when the detector reports a table in 32-333;
- "the lobby" is the place named lobby, never the elevators (alias "elevator lobby");
- "the elevators" is the place of that name, never one of the elevator objects inside it.
"""

from __future__ import annotations

import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.graph.structure import plan_structure, world_entities
from factorgraph_nl.language import parse_command
from factorgraph_nl.models.landmarks import EXACT, UNMATCHED, normalise, score_entities
from factorgraph_nl.testing import sdc
from factorgraph_nl.world.entities import Entity

WILLOW_OFFICES = [f"32-3{n}" for n in (30, 31, 32, 33, 35, 37, 41, 43, 45)]


@pytest.fixture(scope="module")
def willow():
    from factorgraph_nl.world import load_world

    return load_world("willow")


@pytest.fixture(scope="module")
def house():
    from factorgraph_nl.world import load_world

    return load_world("aws-small-house")


def _scene(world, *people: str) -> list[Entity]:
    return [Entity(name, "person", name) for name in people] + world_entities(world)


def _scores(entities, phrase: str) -> dict[str, float]:
    scores = score_entities("landmark", phrase, entities)
    return {e.label: float(s) for e, s in zip(entities, scores, strict=True)}


def _domain(entities, clause) -> tuple[str, ...]:
    everything = {"you": Entity("you", "robot", "you")} | {e.label: e for e in entities}
    plan = plan_structure([clause], everything, CandidateConfig())
    return plan.domains["landmark[0]"]


@pytest.mark.parametrize(
    ("command", "landmarks"),
    [
        ("Go to the women's restroom.", ["the women's restroom"]),
        ("Take the guest to room 32-331.", ["the guest", "room 32-331"]),
    ],
)
def test_the_parser_keeps_possessives_and_room_numbers_in_the_span(command, landmarks) -> None:
    assert [s.landmark_text for s in parse_command(command).sdcs] == landmarks


def test_room_numbers_are_one_token() -> None:
    assert normalise("Room 32-331") == "room 32-331"
    assert normalise("the women's restroom") == "women restroom"


def test_the_womens_restroom_is_not_the_mens(willow) -> None:
    entities = _scene(willow, "doctor")
    scores = _scores(entities, "the women's restroom")
    assert scores["women's restroom"] == EXACT
    assert scores["men's restroom"] <= UNMATCHED
    assert _domain(entities, sdc("go", "to", "the women's restroom")) == ("women's restroom",)


def test_the_generic_restroom_still_offers_both_restrooms(willow) -> None:
    # "restroom" is an alias of the men's room only, but names the women's room as well.
    domain = _domain(_scene(willow), sdc("go", "to", "the restroom"))
    assert set(domain) == {"men's restroom", "women's restroom"}


def test_the_lobby_is_the_lobby_not_the_elevator_lobby(willow) -> None:
    # willow.places.yaml: a place named "lobby", and "elevators" with the alias "elevator lobby".
    entities = _scene(willow)
    scores = _scores(entities, "the lobby")
    assert scores["lobby"] == EXACT
    assert scores["elevators"] <= UNMATCHED
    assert _domain(entities, sdc("go", "through", "the lobby")) == ("lobby",)


def test_the_elevators_are_the_place_not_an_elevator_in_it(willow) -> None:
    # willow.places.yaml: the place "elevators" holds the objects "elevator 1" and "elevator 2".
    entities = _scene(willow)
    scores = _scores(entities, "the elevators")
    assert scores["elevators"] == EXACT
    assert scores["elevator 1"] <= UNMATCHED and scores["elevator 2"] <= UNMATCHED
    assert _domain(entities, sdc("go", "away from", "the elevators")) == ("elevators",)


@pytest.mark.parametrize("phrase", ["room 32-331", "office 32-331", "32-331"])
def test_a_room_number_matches_only_its_own_office(willow, phrase: str) -> None:
    entities = _scene(willow, "guest")
    scores = _scores(entities, phrase)
    assert scores["32-331"] == EXACT
    assert all(scores[o] <= UNMATCHED for o in WILLOW_OFFICES if o != "32-331")
    assert _domain(entities, sdc(None, "to", phrase)) == ("32-331",)


def test_an_unknown_room_number_matches_no_office(willow) -> None:
    scores = _scores(_scene(willow), "room 32-999")
    assert all(scores[o] <= UNMATCHED for o in WILLOW_OFFICES)


def test_the_guest_is_the_person_not_the_guest_room(house, willow) -> None:
    for world in (house, willow):
        entities = _scene(world, "guest")
        scores = _scores(entities, "the guest")
        assert scores["guest"] == EXACT
        assert max(s for label, s in scores.items() if label != "guest") <= UNMATCHED
        assert _domain(entities, sdc("bring", None, "the guest")) == ("guest",)


def test_the_guest_room_is_still_the_study(house) -> None:
    entities = _scene(house, "guest")
    assert _domain(entities, sdc("go", "to", "the guest room")) == ("study",)


def test_the_person_never_grounds_to_a_place(house) -> None:
    entities = _scene(house, "guest", "nurse")
    assert set(_domain(entities, sdc("follow", None, "the person"))) == {"guest", "nurse"}


def test_the_womens_restroom_in_the_house_is_its_bathroom(house) -> None:
    # No women's restroom there: the one bathroom is the best (head-noun) match.
    domain = _domain(_scene(house, "doctor"), sdc("go", "to", "the women's restroom"))
    assert domain == ("bathroom",)


@pytest.mark.parametrize("seed", [1504, 0, 1, 2, 3])
def test_the_seminar_room_beats_detected_objects(willow, seed: int) -> None:
    from factorgraph_nl.evaluation.detector import auto_world

    entities = _scene(auto_world(willow, seed), "man")
    scores = _scores(entities, "the seminar room")
    assert scores["seminar room"] == EXACT
    assert max(s for label, s in scores.items() if label != "seminar room") <= UNMATCHED
    assert _domain(entities, sdc("go", "to", "the seminar room")) == ("seminar room",)


def test_the_kitchen_without_a_kitchen_still_uses_what_is_inside() -> None:
    # Nothing is named kitchen, so the object statistics still decide (Sec. 4.2).
    rooms = [
        Entity("room 3", "place", "room 3", contents=("refrigerator",)),
        Entity("room 4", "place", "room 4", contents=("couch",)),
    ]
    scores = _scores(rooms, "the kitchen")
    assert UNMATCHED < scores["room 4"] < scores["room 3"] < EXACT
