"""The temporal corpus's conditions part: its places on willow-2010, its gold clauses, and
the example commands people gave."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.evaluation.corpus import load_corpus
from factorgraph_nl.language import parse_command
from factorgraph_nl.world import load_world
from factorgraph_nl.world.places_file import load_places

DATA = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data"
CORPUS = DATA / "evaluation_temporal"
PLACES = CORPUS / "conditions" / "willow-2010.places.yaml"
CONDITIONS = [e for e in load_corpus(CORPUS) if e.path.parent.name == "conditions"]


def test_the_conditions_part_has_twenty_one_scenarios_on_two_maps():
    assert len(CONDITIONS) == 21
    maps = {e.map for e in CONDITIONS}
    assert maps == {"willow-2010", "willow"}
    assert sum(e.map == "willow-2010" for e in CONDITIONS) == 11


def test_the_willow_2010_places_are_floor_and_apart():
    world = load_world(DATA / "maps" / "willow-2010" / "willow-2010.yaml")
    places = load_places(PLACES).places
    assert len(places) == 8
    for place in places:
        lo, hi = place.polygon.min(axis=0), place.polygon.max(axis=0)
        xs, ys = np.meshgrid(np.arange(lo[0], hi[0], 0.2), np.arange(lo[1], hi[1], 0.2))
        grid = np.stack([xs.ravel(), ys.ravel()], axis=1)
        inside = grid[place.contains(grid)]
        assert world.roadmap.is_free(inside).mean() >= 0.75, place.name
        for other in places:
            if other is not place:
                assert not other.contains(inside).any(), (place.name, other.name)


def test_the_map_ships_without_these_places():
    assert not (DATA / "maps" / "willow-2010" / "willow-2010.places.yaml").exists()


def _as_gold(sdc):
    data = sdc.to_json()
    data.pop("figure")
    data["verb"] = sdc.verb_name
    if sdc.landmark_refers_to and sdc.landmark_refers_to not in ("speaker", "here"):
        data["landmark"] = sdc.landmark_refers_to  # the gold names whom a pronoun means
    return data


def _key(sdc):
    condition = sdc.get("condition") or {}
    inner = condition.get("sdc") or {}
    return (
        sdc.get("verb"),
        sdc.get("relation"),
        sdc.get("landmark"),
        condition.get("kind"),
        tuple(inner.get(k) for k in ("figure", "verb", "relation", "landmark")),
    )


@pytest.mark.parametrize("entry", CONDITIONS, ids=lambda e: e.id)
def test_the_parser_gives_the_gold_clauses(entry):
    parsed = parse_command(entry.load().command)
    assert [_key(_as_gold(s)) for s in parsed.sdcs] == [_key(g) for g in entry.expected]


@pytest.mark.parametrize(
    "command",
    [
        "Wait at the elevators until Tom arrives, then bring him to the lounge.",
        "When you see the nurse, follow her.",
        "Follow Maria until she stops, then come back.",
        "Go down the hall until you reach the kitchen.",
        "Go down the hall until you reach the kitchen, then turn left.",
        "Go to the copy room and then return.",
    ],
)
def test_the_example_commands_are_shipped(command):
    assert command in {e.load().command for e in CONDITIONS}
