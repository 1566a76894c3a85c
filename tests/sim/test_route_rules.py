"""The judge's route rules on made-up runs through a hall with offices off it.

The robot's paths are written by hand (through a door, past it, turning the other way);
the offices' doors are where the map has them (factorgraph_nl.testing.routes).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from factorgraph_nl.language.routes import RouteStep
from factorgraph_nl.sim.judge_rules import ClauseContext
from factorgraph_nl.sim.route_rules import hall, take_door, turn
from factorgraph_nl.sim.rules import Segment, Thresholds
from factorgraph_nl.testing.routes import NORTH_DOORS, SOUTH_DOORS, offices_world


@pytest.fixture(scope="module")
def world():
    return offices_world()


def _run(*corners: tuple[float, float], step: float = 0.1) -> np.ndarray:
    """The robot's positions along straight legs between ``corners``, every ``step`` m."""
    points = [np.array(corners[0], float)]
    for a, b in itertools.pairwise(corners):
        a, b = np.array(a, float), np.array(b, float)
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        points += [a + (b - a) * k / n for k in range(1, n + 1)]
    return np.array(points)


def _judge(rule, step: RouteStep, robot: np.ndarray, world) -> bool:
    seg = Segment(0, np.arange(len(robot)) * 0.1, robot, Thresholds())
    extra = {"route": step, "map": world, "robot": robot, "begin": 0}
    clause = ClauseContext(rule.__name__, None, None, None, seg, extra=extra)
    return bool(rule(clause).holds[-1])


NORTH_2 = NORTH_DOORS[1]


def test_through_the_second_door_on_the_left_holds(world):
    robot = _run((1.5, 6.0), (NORTH_2, 6.0), (NORTH_2, 9.0))
    assert _judge(take_door, RouteStep("door", "left", 2, "door"), robot, world)


def test_through_the_first_door_is_not_the_second(world):
    robot = _run((1.5, 6.0), (NORTH_DOORS[0], 6.0), (NORTH_DOORS[0], 9.0))
    assert not _judge(take_door, RouteStep("door", "left", 2, "door"), robot, world)


def test_the_right_side_door_is_not_on_the_left(world):
    robot = _run((1.5, 6.0), (SOUTH_DOORS[0], 6.0), (SOUTH_DOORS[0], 3.0))
    assert not _judge(take_door, RouteStep("door", "left", 1, "door"), robot, world)
    assert _judge(take_door, RouteStep("door", "right", 1, "door"), robot, world)


def test_stopping_in_the_doorway_is_not_through(world):
    robot = _run((1.5, 6.0), (NORTH_2, 6.0), (NORTH_2, 7.1))
    assert not _judge(take_door, RouteStep("door", "left", 2, "door"), robot, world)


def test_sides_swap_when_the_robot_goes_the_other_way(world):
    robot = _run((19.0, 6.0), (SOUTH_DOORS[1], 6.0), (SOUTH_DOORS[1], 3.0))
    assert _judge(take_door, RouteStep("door", "left", 1, "door"), robot, world)


def test_a_left_turn_at_a_junction_holds_and_a_right_one_does_not(world):
    left = _run((1.5, 6.0), (NORTH_DOORS[0], 6.0), (NORTH_DOORS[0], 9.0))
    right = _run((1.5, 6.0), (SOUTH_DOORS[0], 6.0), (SOUTH_DOORS[0], 3.0))
    assert _judge(turn, RouteStep("turn", "left"), left, world)
    assert not _judge(turn, RouteStep("turn", "left"), right, world)
    assert _judge(turn, RouteStep("turn", "right"), right, world)


def test_going_straight_on_is_no_turn(world):
    robot = _run((1.5, 6.0), (18.0, 6.0))
    assert not _judge(turn, RouteStep("turn", "left"), robot, world)
    assert _judge(hall, RouteStep("hall"), robot, world)


def test_down_the_hall_needs_some_way_along_it(world):
    robot = _run((1.5, 6.0), (3.5, 6.0))
    assert not _judge(hall, RouteStep("hall"), robot, world)


def test_a_route_clause_without_the_map_fails_with_a_reason():
    seg = Segment(0, np.arange(2.0), np.zeros((2, 2)), Thresholds())
    check = take_door(ClauseContext("take door", "take", "on your right", None, seg))
    assert not check.holds.any() and "map" in check.explain(1)


def _hall_with_a_slot():
    """A hall 2 m wide ending at x = 15, with a slot 0.3 m wide (narrower than any robot)
    going on 7 m beyond its far wall: a laser map's sliver between two walls."""
    from factorgraph_nl.world import world_from_map
    from factorgraph_nl.world.maps import OccupancyMap

    grid = np.full((40, 240), 100, dtype=np.int8)
    grid[10:30, 5:150] = 0  # the hall, y 1-3
    grid[19:22, 150:220] = 0  # the slot, 0.3 m wide
    return world_from_map(OccupancyMap.from_array(grid, resolution=0.1, name="slot"))


def test_the_end_of_the_hall_is_where_the_robot_could_get_to():
    world = _hall_with_a_slot()
    robot = _run((1.5, 2.0), (13.8, 2.0))  # stopped 1.2 m short of the far wall
    assert _judge(hall, RouteStep("hall end"), robot, world)
    short = _run((1.5, 2.0), (9.0, 2.0))  # 6 m short
    assert not _judge(hall, RouteStep("hall end"), short, world)


def _hall_with_a_bend():
    """A hall 2 m wide east from x = 0.5 to 12 (y 1-3) that bends north at x 10-12 up to
    y = 15, with an office (x 5-8, y 4-8) off its first leg through a door at x 6-7."""
    from factorgraph_nl.world import world_from_map
    from factorgraph_nl.world.maps import OccupancyMap

    grid = np.full((160, 130), 100, dtype=np.int8)
    grid[10:30, 5:120] = 0  # the first leg
    grid[10:150, 100:120] = 0  # the bend and the second leg
    grid[40:80, 50:80] = 0  # the office
    grid[30:40, 60:70] = 0  # its door
    return world_from_map(OccupancyMap.from_array(grid, resolution=0.1, name="bend"))


def _judge_until(robot: np.ndarray, world) -> tuple[bool, str]:
    seg = Segment(0, np.arange(len(robot)) * 0.1, robot, Thresholds())
    extra = {
        "route": RouteStep("hall"),
        "map": world,
        "robot": robot,
        "begin": 0,
        "ends_at_event": True,
    }
    check = hall(ClauseContext("hall", "go", "down", "the hall", seg, extra=extra))
    return bool(check.holds[-1]), check.explain(len(robot) - 1)


def test_down_the_hall_until_an_event_follows_the_hall_round_its_bend():
    world = _hall_with_a_bend()
    robot = _run((1.5, 2.0), (11.0, 2.0), (11.0, 14.0))
    assert not _judge(hall, RouteStep("hall"), robot, world)  # 12 m off the first leg's line
    held, words = _judge_until(robot, world)
    assert held, words


def test_down_the_hall_until_an_event_does_not_allow_a_detour_through_an_office():
    world = _hall_with_a_bend()
    robot = _run((1.5, 2.0), (6.5, 2.0), (6.5, 7.0), (6.5, 2.0), (11.0, 2.0), (11.0, 14.0))
    held, words = _judge_until(robot, world)
    assert not held and "strayed" in words


def test_down_the_hall_until_an_event_starts_straight_down_the_hall():
    world = _hall_with_a_bend()
    # east for 1.5 m, then into the office: 5 m off the hall before it got 4 m along it
    robot = _run((5.0, 2.0), (6.5, 2.0), (6.5, 7.0), (6.5, 2.0), (11.0, 2.0), (11.0, 14.0))
    held, words = _judge_until(robot, world)
    assert not held and "not straight down it" in words
