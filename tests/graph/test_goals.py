"""Goal-directed candidates (factorgraph_nl.candidates.goals): where they end, and when they are
left out."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.candidates.goals import MAX_SPUR, PERSON_STANDOFF, Goal, goal_routes
from factorgraph_nl.control import build_graph
from factorgraph_nl.testing import corridor_world, sdc

LINE = np.array([[0.0, 0.0], [10.0, 0.0]])


def routes(goals, *, reach=20.0, free=lambda a, b: True, polylines=None, ends=None):
    polylines = polylines or [LINE]
    return goal_routes(
        [f"+{i}" for i in range(len(polylines))],
        polylines,
        ends or [[10.0]] * len(polylines),
        [[i] for i in range(len(polylines))],
        goals,
        reach=reach,
        segment_is_free=free,
    )


def test_a_goal_beside_the_path_is_reached_by_a_spur_from_the_closest_point() -> None:
    labels, polys, ends, ids = routes([Goal("door", (6.0, 2.0))])
    assert labels == ["+0@door"]
    # Cut at x = 6 (the foot of the perpendicular), then 2 m north.
    assert polys[0][-2].tolist() == [6.0, 0.0]
    assert polys[0][-1].tolist() == [6.0, 2.0]
    assert ends == [[8.0]] and ids == [[0]]


def test_a_person_goal_stops_short_of_them() -> None:
    _, polys, _, _ = routes([Goal("bob", (3.0, 2.0), standoff=PERSON_STANDOFF)])
    assert np.linalg.norm(polys[0][-1] - [3.0, 2.0]) == pytest.approx(PERSON_STANDOFF)


def test_goals_too_far_beyond_the_horizon_or_behind_walls_get_no_candidate() -> None:
    far_off_path = Goal("far", (5.0, MAX_SPUR + 0.5))
    beyond_reach = Goal("late", (9.0, 0.5))
    assert routes([far_off_path])[0] == []
    assert routes([beyond_reach], reach=4.0)[0] == []
    assert routes([Goal("walled", (5.0, 1.0))], free=lambda a, b: False)[0] == []


def test_the_path_that_gets_there_soonest_is_cut() -> None:
    detour = np.array([[0.0, 0.0], [0.0, 5.0], [8.0, 5.0], [8.0, 1.0]])
    labels, polys, _, _ = routes(
        [Goal("spot", (8.0, 0.5))], polylines=[detour, LINE], ends=[[17.0], [10.0]]
    )
    assert labels == ["+1@spot"]  # along the line: 8 m + 0.5 m, not 17 m round
    assert polys[0][-1].tolist() == [8.0, 0.5]


def test_graph_candidates_end_at_the_landmark_and_the_kitchen_goal_is_inside() -> None:
    world = corridor_world()
    config = CandidateConfig(depth=2, max_paths=20, horizon_seconds=20)
    graph = build_graph(
        [sdc("go", "to", "kitchen")], world, history=[[2.0, 1.0]], candidates=config
    )
    paths = graph.paths("robot_path")
    goal = [i for i, label in enumerate(paths.labels) if label.endswith("@kitchen")]
    assert len(goal) == 1
    end = paths.states[goal[0], -1]
    assert bool(world.places.place("kitchen").contains(end))
    # The breadth-first candidates are all still there, first and in order.
    plain = build_graph([sdc("go", "to", "lounge")], world, history=[[2.0, 1.0]], candidates=config)
    shared = [label for label in paths.labels if "@" not in label]
    assert shared == [label for label in plain.paths("robot_path").labels if "@" not in label]


def test_a_goal_no_spur_reaches_is_reached_by_the_route_fallback() -> None:
    def route(a, b):  # round a wall: up, across, down
        return np.array([a, [a[0], 4.0], [b[0], 4.0], b])

    walled = Goal("room", (5.0, 2.0))
    labels, polys, ends, ids = routes([walled], free=lambda a, b: False)
    assert labels == []
    labels, polys, ends, ids = goal_routes(
        ["stay", "+0"],
        [LINE[:1], LINE],
        [[], [10.0]],
        [[], [0]],
        [walled, Goal("bob", (5.0, 2.0), standoff=1.0)],
        reach=20.0,
        segment_is_free=lambda a, b: False,
        route=route,
    )
    assert labels == ["~@room", "~@bob"]
    assert polys[0].tolist() == [[0.0, 0.0], [0.0, 4.0], [5.0, 4.0], [5.0, 2.0]]
    assert ends[0] == [pytest.approx(4.0 + 5.0 + 2.0)] and ids[0] == [-1]
    assert polys[1][-1].tolist() == [5.0, 3.0]  # 1 m short of bob, along the route
    # Too long for the horizon: no candidate at all.
    assert (
        goal_routes(
            ["stay"],
            [LINE[:1]],
            [[]],
            [[]],
            [walled],
            reach=5.0,
            segment_is_free=lambda a, b: False,
            route=route,
        )[0]
        == []
    )
