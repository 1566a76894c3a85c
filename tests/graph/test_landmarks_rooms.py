"""Landmarks grounded through the object-to-room table: unnamed rooms, synonyms, unknowns.

Expected values are read from the shipped table file (models/params/object_rooms.json)
with json, independently of the landmark family, and combined by the documented rules of
models/landmarks.py: p = 0.9 · max over the objects inside of P(room | class) (a quarter of
that for an object within 2 m outside), an exact class match 0.9, the floor 1e-4.
"""

from __future__ import annotations

import json
import math
from functools import lru_cache

import numpy as np
import pytest

from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.structure import GroundingWarning, world_entities
from factorgraph_nl.models.landmarks import (
    EXACT,
    HEAD,
    UNMATCHED,
    object_landmark,
    place_landmark,
    score_entities,
)
from factorgraph_nl.models.paramfile import params_dir
from factorgraph_nl.testing import sdc
from factorgraph_nl.world.entities import Entity


@lru_cache(maxsize=1)
def _table() -> dict:
    payload = json.loads((params_dir() / "object_rooms.json").read_text())["payload"]
    return payload["rooms_given_object"]


def _p(class_name: str, room: str) -> float:
    return _table()[class_name].get(room, 0.0)


@lru_cache(maxsize=1)
def _rooms_world():
    """A 30 m corridor (y 0-2 m) with three unnamed rooms north of it (y 2-6 m).

    room 1 (x 0-6) holds a refrigerator and a sink, room 2 (x 10-16) a couch,
    room 3 (x 20-26) a toilet; a plant stands in the corridor 1 m south of room 2.
    """
    from factorgraph_nl.world import World
    from factorgraph_nl.world.maps import OccupancyMap
    from factorgraph_nl.world.places import Place, Places, SceneObject
    from factorgraph_nl.world.roadmap import build_roadmap

    grid = np.full((62, 302), 100, dtype=np.int8)
    grid[1:21, 1:301] = 0  # corridor
    for x0 in (0, 100, 200):
        grid[21:61, x0 + 1 : x0 + 61] = 0  # a room above the corridor
    occupancy = OccupancyMap.from_array(grid, resolution=0.1, name="rooms")
    room = lambda name, x0: Place.from_polygon(  # noqa: E731
        name, [[x0, 2.1], [x0 + 6, 2.1], [x0 + 6, 6.1], [x0, 6.1]]
    )
    places = Places(
        (room("room 1", 0), room("room 2", 10), room("room 3", 20)),
        (
            SceneObject("refrigerator 1", "refrigerator", np.array([1.0, 5.0])),
            SceneObject("sink 1", "sink", np.array([3.0, 5.0])),
            SceneObject("couch 1", "couch", np.array([13.0, 4.0])),
            SceneObject("toilet 1", "toilet", np.array([23.0, 5.0])),
            SceneObject("plant 1", "plant", np.array([13.0, 1.1])),
        ),
        "",
    )
    return World("rooms", occupancy, build_roadmap(occupancy), places, None)


def _scores(phrase: str) -> dict[str, float]:
    entities = world_entities(_rooms_world())
    values = score_entities("landmark", phrase, entities)
    return {e.label: float(v) for e, v in zip(entities, values, strict=True)}


def _best(phrase: str) -> str:
    scores = _scores(phrase)
    return max(scores, key=scores.get)


def test_world_entities_list_objects_inside_and_near() -> None:
    places = {e.label: e for e in world_entities(_rooms_world()) if e.kind == "place"}
    assert places["room 1"].inside == ("refrigerator", "sink")
    assert places["room 2"].inside == ("couch",)
    assert places["room 2"].nearby == ("plant",)  # 1 m outside its south wall
    assert places["room 1"].nearby == ()


def test_the_kitchen_grounds_the_unnamed_room_with_the_refrigerator() -> None:
    scores = _scores("the kitchen")
    assert _best("the kitchen") == "room 1"
    fridge_or_sink = max(_p("refrigerator", "kitchen"), _p("sink", "kitchen"))
    assert scores["room 1"] == pytest.approx(math.log(0.9 * fridge_or_sink))
    # room 2: its couch inside, or (half weight) the plant just outside it
    room_2 = 0.9 * max(_p("couch", "kitchen"), 0.25 * _p("plant", "kitchen"))
    assert scores["room 2"] == pytest.approx(max(math.log(room_2), UNMATCHED))
    assert scores["room 1"] > scores["room 2"] + 1.0


def test_the_fridge_grounds_the_refrigerator_object() -> None:
    scores = _scores("the fridge")
    assert _best("the fridge") == "refrigerator 1"
    assert scores["refrigerator 1"] == pytest.approx(EXACT)
    assert _best("the fridges") == "refrigerator 1"  # plural folded


def test_the_bathroom_grounds_the_room_with_the_toilet() -> None:
    assert _best("the bathroom") == "room 3"
    assert _best("the restroom") == "room 3"
    assert _scores("the bathroom")["room 3"] == pytest.approx(
        math.log(0.9 * _p("toilet", "restroom"))
    )


def test_the_living_room_grounds_the_room_with_the_couch() -> None:
    assert _best("the living room") == "room 2"


def test_a_nearby_object_counts_less_than_one_inside() -> None:
    outside = Entity("a", "place", "a", contents=("near:refrigerator",))
    inside = Entity("b", "place", "b", contents=("refrigerator",))
    scores = place_landmark("the kitchen", [outside, inside])
    assert scores[1] == pytest.approx(math.log(0.9 * _p("refrigerator", "kitchen")))
    assert scores[0] == pytest.approx(math.log(0.9 * 0.25 * _p("refrigerator", "kitchen")))


def test_a_room_type_matches_a_differently_named_place() -> None:
    places = [Entity("women's restroom", "place", "women's restroom")]
    assert place_landmark("the bathroom", places)[0] >= HEAD
    assert place_landmark("the break room", [Entity("kitchen", "place", "kitchen")])[0] >= HEAD


def test_an_object_phrase_scores_the_places_of_its_room_type() -> None:
    copy_room = Entity("copy room", "place", "copy room")
    lounge = Entity("lounge", "place", "lounge")
    scores = place_landmark("the copier", [copy_room, lounge])
    assert scores[0] == pytest.approx(math.log(0.25 * _p("copier", "printer room")))
    assert scores[1] == UNMATCHED


def test_a_room_phrase_scores_objects_by_the_table() -> None:
    toilet = Entity("toilet 1", "object", "toilet 1", class_name="toilet")
    couch = Entity("couch 1", "object", "couch 1", class_name="couch")
    scores = object_landmark("the restroom", [toilet, couch])
    assert scores[0] == pytest.approx(math.log(0.25 * _p("toilet", "restroom")))
    assert scores[1] == pytest.approx(max(math.log(0.25 * _p("couch", "restroom")), UNMATCHED))


def test_an_unknown_phrase_gets_the_finite_floor_and_a_warning() -> None:
    assert set(_scores("the zoo").values()) == {UNMATCHED}
    with pytest.warns(GroundingWarning, match="the zoo"):
        graph = build_graph([sdc("go", "to", "the zoo")], _rooms_world(), history=[5, 1])
    assert any("the zoo" in w for w in graph.warnings)
    assert np.isfinite(UNMATCHED)


def test_the_kitchen_graph_grounds_room_1() -> None:
    graph = build_graph([sdc("go", "to", "the kitchen")], _rooms_world(), history=[5, 1])
    assert graph.variables["landmark[0]"].labels[0] == "room 1"
    assert not graph.warnings
