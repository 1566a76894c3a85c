"""Route clauses in the planner: which door, which turn, how far down the hall.

On a made-up hall with offices off it (factorgraph_nl.testing.routes), whose doors are
where the map says, not where the code under test says.
"""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.candidates.routes import route_score
from factorgraph_nl.control import build_graph, solve
from factorgraph_nl.language.parser import parse_command
from factorgraph_nl.language.routes import RouteStep
from factorgraph_nl.testing.routes import NORTH_DOORS, SOUTH_DOORS, offices_world


@pytest.fixture(scope="module")
def world():
    return offices_world()


@pytest.mark.parametrize(
    ("start", "side", "ordinal", "door_x", "north"),
    [
        ((1.5, 6.0), "left", 1, NORTH_DOORS[0], True),  # heading east: north is left
        ((1.5, 6.0), "left", 2, NORTH_DOORS[1], True),
        ((1.5, 6.0), "right", 2, SOUTH_DOORS[1], False),
        ((19.0, 6.0), "left", 1, SOUTH_DOORS[1], False),  # heading west: south is left
        ((19.0, 6.0), "right", 3, NORTH_DOORS[0], True),
        ((10.0, 6.0), "left", 1, NORTH_DOORS[2], True),  # ahead of where it stands only
    ],
)
def test_the_nth_door_on_a_side_is_counted_along_the_heading(
    world, start, side, ordinal, door_x, north
):
    history = np.array([start]) if start[0] != 10.0 else np.array([[8.0, 6.0], [10.0, 6.0]])
    score = route_score(RouteStep("door", side, ordinal, "door"), history, world)
    assert score.door is not None
    assert abs(score.door.xy[0] - door_x) <= 0.5
    assert (score.room[1] > 0.5) == north  # into the office, away from the hall


def test_no_such_door_is_said(world):
    score = route_score(RouteStep("door", "right", 3, "door"), np.array([[1.5, 6.0]]), world)
    assert score.door is None and "no such door" in score.describe()


def _plan_end(world, command, start):
    graph = build_graph(parse_command(command).sdcs, world, history=[start], command=command)
    plan = solve(graph)
    label = plan.assignment["robot_path"]
    paths = graph.paths("robot_path")
    return paths.states[paths.labels.index(label), -1]


def test_the_plan_goes_through_the_second_door_on_the_left(world):
    end = _plan_end(world, "Take the second door on your left.", (1.5, 6.0))
    assert end[1] > 7.5 and abs(end[0] - NORTH_DOORS[1]) < 1.6  # in the second north office


def test_the_plan_turns_left_into_the_first_branch(world):
    end = _plan_end(world, "Take a left.", (1.5, 6.0))
    assert end[1] > 7.5 and abs(end[0] - NORTH_DOORS[0]) < 1.6


def test_the_plan_turns_right_not_left(world):
    end = _plan_end(world, "Turn right.", (1.5, 6.0))
    assert end[1] < 4.5  # into an office south of the hall


def test_down_the_hall_goes_along_it(world):
    end = _plan_end(world, "Go down the hall.", (1.5, 6.0))
    assert end[0] > 6.0 and 5.0 < end[1] < 7.0


def test_a_turn_scores_by_its_angle(world):
    score = route_score(RouteStep("turn", "left"), np.array([[1.5, 6.0]]), world)
    from factorgraph_nl.world.paths import PathSet

    left = [[1.5, 6.0], [4.0, 6.0], [4.0, 9.0]]
    right = [[1.5, 6.0], [6.5, 6.0], [6.5, 3.0]]
    straight = [[1.5, 6.0], [9.0, 6.0], [12.0, 6.0]]
    paths = PathSet.from_states(np.array([[1.5, 6.0]]), np.array([left, right, straight]), dt=1.0)
    values = score.scores(paths)
    assert values[0] > -1.0 and values[1] < -5.0 and values[2] < -5.0


@pytest.mark.parametrize("aside", [(0.5, 0.5), (0.4, -0.6)])
def test_a_robot_that_only_stepped_aside_grounds_the_door_where_it_stood(world, aside):
    # Out of someone's way, 0.7 m off where the clause's window began: the door is still
    # the first on the left along the hall it stood in (east), not "no such door" facing
    # back west from the spot it stepped to.
    start = np.array([3.0, 6.0])
    history = np.array([start, start + aside])
    stood = route_score(RouteStep("door", "left", 1, "door"), history[:1], world)
    stepped = route_score(RouteStep("door", "left", 1, "door"), history, world)
    assert stepped.door is not None and stood.door is not None
    assert stepped.door.xy.tolist() == stood.door.xy.tolist()


@pytest.mark.parametrize(("past", "door_x"), [(0.3, NORTH_DOORS[1]), (1.5, NORTH_DOORS[2])])
def test_a_door_the_robot_is_beside_is_still_the_first(world, past, door_x):
    # "Go down the hall | and take the first door on the left": the hall clause ended just
    # past a door (0.3 m): that door is still the first; one 1.5 m behind is passed.
    history = np.array([[6.0, 6.0], [NORTH_DOORS[1] + past, 6.0]])
    score = route_score(RouteStep("door", "left", 1, "door"), history, world)
    assert score.door is not None and abs(score.door.xy[0] - door_x) <= 0.5
