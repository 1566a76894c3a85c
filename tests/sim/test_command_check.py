"""Whole-command checks before a run: clauses the planner cannot plan or the judge judge."""

from __future__ import annotations

import pytest

from factorgraph_nl.control.plannable import check_plannable
from factorgraph_nl.errors import UnknownNameError
from factorgraph_nl.language import parse_command
from factorgraph_nl.sim.run import check_judgeable


def _check(text: str) -> None:
    parsed = parse_command(text)
    check_plannable(parsed.command, parsed.sdcs)
    check_judgeable(parsed.command, parsed.sdcs)


@pytest.mark.parametrize(
    "text",
    ["Go to the kitchen.", "Follow the nurse to the lounge.", "go 2 the kitchen"],
)
def test_plannable_and_judgeable_commands_pass(text: str) -> None:
    _check(text)


def test_an_unplannable_verb_names_the_clause_and_the_verbs() -> None:
    with pytest.raises(UnknownNameError) as caught:
        _check("Go to the kitchen, then dance")
    message = str(caught.value)
    assert "clause 2 ('dance')" in message and "'dance'" in message
    assert "follow" in message and "fix:" in message and "\n" not in message


def test_an_unplannable_relation_is_refused() -> None:
    with pytest.raises(UnknownNameError, match=r"clause 1 \('Go right'\) has a relation"):
        _check("Go right.")


def test_return_and_stop_are_refused_exactly_when_the_judge_has_no_rule_for_them() -> None:
    from factorgraph_nl.sim.run import _judge_rules

    registry = _judge_rules()
    if registry is not None and {"return", "stop"} <= registry[1]:
        _check("Go to the copy room and then return.")  # judged by its own rule
        _check("Stop.")
        return
    with pytest.raises(UnknownNameError, match="names no place to go to"):
        _check("Go to the copy room and then return.")
    with pytest.raises(UnknownNameError, match="verb the judge cannot judge 'stop'"):
        _check("Stop.")


def _scenario(tmp_path, command: str, people: list[dict]):
    import yaml

    from factorgraph_nl.sim.scenario import load_scenario

    data = {
        "schema": "factorgraph_nl/scenario@1",
        "map": "willow",
        "command": command,
        "robot": {"at": "north hallway"},
        "people": people,
        "limits": {"max_time": 60},
        "seed": 0,
    }
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    return load_scenario(path)


def test_a_description_picks_the_described_person_out(tmp_path) -> None:
    from factorgraph_nl.sim.first_step import scenario_graph

    people = [
        {"name": "zoe", "at": "elevators", "description": "woman in the red shirt"},
        {"name": "al", "at": "lobby", "description": "man with the cart"},
    ]
    for command, who in (
        ("Follow the man with the cart.", "al"),
        ("Follow the woman in the red shirt.", "zoe"),
    ):
        scenario = _scenario(tmp_path, command, people)
        graph = scenario_graph(parse_command(command), scenario)
        assert graph.variables["landmark[0]"].labels[0] == who, command


def test_a_pronoun_among_people_out_of_view_is_refused_naming_them(tmp_path) -> None:
    from factorgraph_nl.sim.first_step import scenario_graph

    people = [{"name": "zoe", "at": "kitchen"}, {"name": "al", "at": "lobby"}]
    scenario = _scenario(tmp_path, "Follow her.", people)
    with pytest.raises(UnknownNameError, match="refers to nobody") as caught:
        scenario_graph(parse_command("Follow her."), scenario)
    assert "al, zoe" in str(caught.value)


def test_a_landmark_the_roadmap_cannot_reach_is_refused() -> None:
    from types import SimpleNamespace

    from factorgraph_nl.errors import GraphError, MapError
    from factorgraph_nl.sim.first_step import _check_reachable
    from factorgraph_nl.testing import sdc
    from factorgraph_nl.world.entities import Entity, Region

    vault = Entity("vault", "place", "vault", region=Region.disc((9.0, 9.0), 1.0))

    class Roadmap:
        def free_point_in(self, region):
            return region.centroid

        def route(self, start, goal):
            raise MapError("route goal cannot be reached", fix="none")

    graph = SimpleNamespace(
        sdcs=[sdc("go", "to", "the vault")],
        variables={"landmark[0]": None},
        domain_entities=lambda variable: [vault],
    )
    with pytest.raises(GraphError, match="clause 1's landmark cannot be reached") as caught:
        _check_reachable(graph, SimpleNamespace(roadmap=Roadmap()), (0.0, 0.0))
    assert "place 'vault'" in str(caught.value) and "fix:" in str(caught.value)


@pytest.mark.parametrize(
    "text",
    [
        "Turn left at the corridor.",
        "Go down the hall until you reach the kitchen, then turn left.",
        "Take the second door on your right.",
    ],
)
def test_route_directions_pass_both_checks(text: str) -> None:
    # planned and judged as routes (graph/routes.py, sim/route_rules.py), not refused
    # because "turn" has no verb family or "left" no relation rule
    _check(text)


def test_a_route_clause_cut_short_by_its_condition_is_judged_on_its_own_steps() -> None:
    from types import SimpleNamespace

    import numpy as np

    from factorgraph_nl.language.routes import RouteStep
    from factorgraph_nl.sim.judge_rules import ClauseContext
    from factorgraph_nl.sim.route_rules import route_context
    from factorgraph_nl.sim.rules import Segment, Thresholds

    # "down the hall until you reach the kitchen": the segment ends at the event (step 6)
    seg = Segment(2, np.arange(4.0), np.zeros((4, 2)), Thresholds())
    context = ClauseContext("hall", "go", "down", "the hall", seg)
    whole_run = SimpleNamespace(robot=np.zeros((10, 2)), map=None)
    extra = route_context(context, [RouteStep("hall")], 0, [], whole_run, None, 2).extra
    assert len(extra["robot"]) == 2 + seg.size
