"""The controller on clauses with conditions: a gated clause waits for its event, an
'until' clause ends on it, a bare 'come back' returns, and a stalled clause is not done."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.control.conditions import START_PLACE, planned_clause
from factorgraph_nl.control.controller import Controller
from factorgraph_nl.control.controller_config import ControllerConfig
from factorgraph_nl.control.observations import Observation
from factorgraph_nl.language import parse_command
from factorgraph_nl.testing import corridor_world
from factorgraph_nl.world.path_config import CandidateConfig

CONFIG = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))


def _controller(text):
    parsed = parse_command(text)
    return Controller(parsed.sdcs, corridor_world(), CONFIG, dt=0.5, command=parsed.command)


def test_a_gated_clause_stands_still_until_its_event():
    controller = _controller("When Tom arrives, go to the kitchen.")
    far = controller.tick(Observation(0.0, (8.0, 1.0), {"tom": (0.5, 1.0)}))
    assert far.route is None and not controller.replans  # waiting: no plan, no motion
    still = controller.tick(Observation(0.5, (8.0, 1.0), {"tom": (3.0, 1.0)}))
    assert still.route is None
    near = controller.tick(Observation(1.0, (8.0, 1.0), {"tom": (6.0, 1.0)}))
    assert near.route is not None and controller.replans  # Tom is 2 m away: it starts
    assert near.route[-1][0] > 8.1  # on its way east to the kitchen


def test_an_until_clause_ends_on_its_event():
    controller = _controller("Wait in the office until Tom arrives, then go to the kitchen.")
    for k in range(8):
        controller.tick(Observation(0.5 * k, (2.0, 1.0), {"tom": (14.0, 1.0)}))
    assert controller.active == 0 and not controller.switches  # still waiting for Tom
    controller.tick(Observation(4.0, (2.0, 1.0), {"tom": (3.5, 1.0)}))
    assert controller.active == 1
    assert [s.reason for s in controller.switches] == ["until"]


def test_go_down_the_hall_until_you_reach_a_place_is_planned_as_going_there():
    (clause,) = parse_command("Go down the hall until you reach the kitchen.").sdcs
    planned = planned_clause(clause)
    assert (planned.relation_name, planned.landmark_text) == ("to", "the kitchen")
    assert planned_clause(parse_command("Go to the lounge.").sdcs[0]).landmark_text == "the lounge"


def test_a_bare_come_back_returns_to_where_the_robot_started():
    controller = _controller("Go to the kitchen and then come back.")
    controller.tick(Observation(0.0, (2.0, 1.0), {}))
    back = controller.sdcs[1]
    assert back.landmark_text == START_PLACE and back.relation_name == "to"
    start = controller.world.places.place(START_PLACE)
    assert bool(start.contains(np.array([[2.0, 1.0]]))[0])
    assert 1 not in controller.groundings  # planned by other words: not reported as its own


def test_a_bare_come_back_returns_to_the_speaker_when_there_is_one():
    parsed = parse_command("Go to the kitchen and then come back.")
    controller = Controller(
        parsed.sdcs, corridor_world(), CONFIG, dt=0.5, command=parsed.command, speaker="ann"
    )
    controller.tick(Observation(0.0, (2.0, 1.0), {"ann": (6.0, 1.0)}))
    assert controller.sdcs[1].landmark_refers_to == "speaker"


def test_a_clause_that_stalls_twice_fails_the_run_instead_of_being_done():
    controller = _controller("Go to the kitchen.")
    controller.tick(Observation(0.0, (2.0, 1.0), {}))
    controller._on_stall()
    assert controller.outcome is None and controller.route is None  # planned afresh
    controller._on_stall()
    assert controller.outcome.status == "failed" and "stalled" in controller.outcome.reason
    assert not controller.switches  # never "done (stalled)"
