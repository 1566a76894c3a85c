"""The route scenarios of the temporal corpus (factorgraph_nl/data/evaluation_temporal/routes):
enough of them, on two maps one of which no other corpus uses, with the gold the parser must
reach for the commands route directions are known by."""

from __future__ import annotations

from pathlib import Path

import pytest

from factorgraph_nl.evaluation.corpus import load_corpus
from factorgraph_nl.language.parser import parse_command

DATA = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data"
OTHER_CORPORA = ("evaluation", "evaluation_beyond", "evaluation_tuw")


@pytest.fixture(scope="module")
def routes():
    return [e for e in load_corpus(DATA / "evaluation_temporal") if e.path.parent.name == "routes"]


def test_at_least_twelve_route_scenarios_on_two_maps(routes):
    assert len(routes) >= 12
    assert {e.map for e in routes} == {"willow", "willow-2010"}


def test_willow_2010_is_used_by_no_other_corpus():
    for name in OTHER_CORPORA:
        assert "willow-2010" not in {e.map for e in load_corpus(DATA / name)}, name


def test_mixtures_with_the_other_verbs_are_there(routes):
    verbs = {verb for e in routes for verb in e.verbs}
    assert {"follow", "meet", "avoid", "bring"} <= verbs


@pytest.mark.parametrize(
    ("command", "gold"),
    [
        ("Take the second door on your right.", [("take", "on your right", "the second door")]),
        ("Take a left.", [("take", None, "a left")]),
        ("Make a right.", [("take", None, "a right")]),
        (
            "Go down the hall and take the third door on the left.",
            [("go", "down", "the hall"), ("take", "on your left", "the third door")],
        ),
    ],
)
def test_route_commands_parse_to_their_shapes(command, gold):
    sdcs = [s.to_json() for s in parse_command(command).sdcs]
    assert len(sdcs) == len(gold)
    for got, want in zip(sdcs, gold, strict=True):
        if want is not None:
            assert (got["verb"], got["relation"], got["landmark"]) == want


def test_the_route_parts_of_a_command_with_until_parse():
    # What "until" makes of the middle clause is the conditions' business, not judged here.
    sdcs = [
        s.to_json()
        for s in parse_command("Go down the hall until you reach the kitchen, then turn left.").sdcs
    ]
    first, last = sdcs[0], sdcs[-1]
    assert (first["verb"], first["relation"], first["landmark"]) == ("go", "down", "the hall")
    assert (last["verb"], last["relation"], last["landmark"]) == ("turn", "left", None)


def test_every_route_command_parses_to_its_gold(routes):
    from factorgraph_nl.sim.scenario import load_scenario

    for entry in routes:
        command = load_scenario(entry.path, check_world=False).command
        sdcs = [s.to_json() for s in parse_command(command).sdcs]
        got = [(s["verb"], s["relation"], s["landmark"]) for s in sdcs]
        want = [(g["verb"], g["relation"], g["landmark"]) for g in entry.expected]
        assert got == want, entry.id


def test_the_second_door_on_the_right_is_shipped(routes):
    from factorgraph_nl.sim.scenario import load_scenario

    commands = {load_scenario(e.path, check_world=False).command for e in routes}
    assert "Take the second door on your right." in commands
