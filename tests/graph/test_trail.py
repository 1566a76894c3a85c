"""The robot's "trail" candidate: a follower goes where the person went
(factorgraph_nl.candidates.trail)."""

import itertools

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.candidates.trail import (
    TRAIL_GAP,
    follow_states,
    trail_walk,
)
from factorgraph_nl.control import build_graph
from factorgraph_nl.errors import MapError
from factorgraph_nl.graph.couplings import trail_row
from factorgraph_nl.models.verbs.follow import follow
from factorgraph_nl.testing import corridor_world, sdc

CONFIG = CandidateConfig(depth=4, max_paths=60, horizon_seconds=12, max_person_paths=4)


def _line(xs, y=1.0):
    xs = np.asarray(xs, dtype=float)
    return np.stack([xs, np.full_like(xs, y)], axis=-1)


def test_the_walk_joins_the_nearest_point_of_the_track_it_can_reach():
    track = _line([4.0, 5.0, 6.0, 7.0])
    walk = trail_walk(np.array([5.2, 2.0]), track, dt=1.0, segment_is_free=lambda a, b: True)
    # straight down onto the track (not back to the footstep at x = 5), then along it
    np.testing.assert_allclose(walk, [[5.2, 2.0], [5.2, 1.0], [6.0, 1.0], [7.0, 1.0]])
    # a join behind a wall is skipped for the nearest one in sight
    blocked = trail_walk(
        np.array([5.2, 2.0]), track, dt=1.0, segment_is_free=lambda a, b: b[0] >= 6.0
    )
    np.testing.assert_allclose(blocked, [[5.2, 2.0], [6.0, 1.0], [7.0, 1.0]])
    standing = _line([4.0, 4.0, 4.0])
    assert trail_walk(np.zeros(2), standing, dt=1.0, segment_is_free=lambda a, b: True) is None


def test_with_no_straight_join_the_walk_goes_through_the_route_to_the_nearest_point():
    track = _line([4.0, 5.0, 6.0, 7.0])
    calls = []

    def round_the_wall(a, b):
        calls.append((np.asarray(a).tolist(), np.asarray(b).tolist()))
        return np.array([a, [5.2, 3.0], [4.8, 3.0], [4.8, 1.5], b])

    walk = trail_walk(
        np.array([5.2, 2.0]),
        track,
        dt=1.0,
        segment_is_free=lambda a, b: False,
        route=round_the_wall,
    )
    # the nearest point on the track is straight below the robot, (5.2, 1.0): the route
    # goes there, then the walk carries on along the track from the next footstep
    assert calls == [([5.2, 2.0], [5.2, 1.0])]
    np.testing.assert_allclose(
        walk,
        [[5.2, 2.0], [5.2, 3.0], [4.8, 3.0], [4.8, 1.5], [5.2, 1.0], [6.0, 1.0], [7.0, 1.0]],
    )
    # without a route, or when the point is off the roadmap, there is no walk
    blocked = {"dt": 1.0, "segment_is_free": lambda a, b: False}
    assert trail_walk(np.array([5.2, 2.0]), track, **blocked) is None

    def off_the_roadmap(a, b):
        raise MapError("route goal is outside the map", fix="-")

    assert trail_walk(np.array([5.2, 2.0]), track, **blocked, route=off_the_roadmap) is None


def test_a_person_coming_round_a_corner_is_joined_through_the_roadmap():
    from factorgraph_nl.world.paths import arc_lengths
    from factorgraph_nl.world.roadmap import _example_roadmap

    roadmap = _example_roadmap()  # a plus of 1 m corridors crossing at (2.5, 2.5)
    robot = np.array([4.2, 2.5])  # in the east arm
    track = np.stack([np.full(4, 2.5), [4.5, 4.0, 3.5, 3.0]], axis=-1)  # down the north arm
    free = roadmap.segment_is_free
    assert not any(free(robot, point) for point in track)  # the corner hides every footstep
    assert trail_walk(robot, track, dt=1.0, segment_is_free=free) is None
    walk = trail_walk(robot, track, dt=1.0, segment_is_free=free, route=roadmap.route)
    np.testing.assert_allclose(walk[0], robot)
    np.testing.assert_allclose(walk[-1], track[-1])  # to where the person is now
    assert all(free(a, b) for a, b in itertools.pairwise(walk))
    # no longer than the L by hand through the crossing's skeleton node, (2.45, 2.45) (the
    # skeleton runs through cell centres), to (2.5, 3.0); no shorter than the straight
    # line through the wall
    corner = np.hypot(4.2 - 2.45, 2.5 - 2.45) + np.hypot(2.5 - 2.45, 3.0 - 2.45)
    length = arc_lengths(walk[None])[0, -1]
    assert np.hypot(1.7, 0.5) <= length <= corner + 1e-6


def test_the_follower_keeps_the_gap_and_its_speed_and_never_backs_up():
    walk = _line([0.0, 2.0, 4.0])
    fast = _line(4.0 + 1.5 * np.arange(1, 9))  # the person walks away faster than the robot
    stops = _line([4.4, 4.8, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0])
    states = follow_states(walk, np.stack([fast, stops]), dt=1.0, robot_speed=1.2)
    start = np.array([[0.0, 1.0]])
    for robot, person in zip(states, (fast, stops), strict=True):
        path = np.vstack([start, robot])
        assert np.linalg.norm(np.diff(path, axis=0), axis=-1).max() <= 1.2 + 1e-9
        assert (np.diff(path[:, 0]) >= -1e-9).all()  # along the corridor, never back
        # never closer than the gap behind the person, measured along the way (here x)
        assert (person[:, 0] - robot[:, 0] >= TRAIL_GAP - 1e-9).all()
    # by hand: 1.2 m a step while free; behind the stopped person it waits at 5.0 - 1.2
    np.testing.assert_allclose(states[0, :, 0], 1.2 * np.arange(1, 9))
    np.testing.assert_allclose(states[1, :, 0], [1.2, 2.4, 3.6, 3.8, 3.8, 3.8, 3.8, 3.8])


def test_where_the_way_doubles_back_the_follower_waits_for_a_straight_line_gap():
    # The person walks on round a hairpin (east along y = 1, back west along y = 2): a gap
    # kept only along the way would put the robot 1 m from them across the bend.
    walk = _line([0.0, 2.0, 4.0])
    back = np.array([[4.8, 1.0], [5.2, 1.5], [4.8, 2.0], [4.0, 2.0], [3.2, 2.0], [2.4, 2.0]])
    held = _line([4.4, 4.6, 4.6, 4.6, 8.0, 11.0])  # stands, then walks off briskly
    for person in (back, held):
        robot = follow_states(walk, person[None], dt=1.0, robot_speed=1.2)[0]
        path = np.vstack([[0.0, 1.0], robot])
        assert (np.linalg.norm(robot - person, axis=-1) >= TRAIL_GAP - 1e-9).all()
        # it catches up at its own speed after waiting, never in one jump
        assert np.linalg.norm(np.diff(path, axis=0), axis=-1).max() <= 1.2 + 1e-9


@pytest.fixture(scope="module")
def follow_graph():
    walked = _line(np.linspace(3.0, 7.8, 7))  # 0.8 m/s east, robot behind at x = 1.5
    return build_graph(
        [sdc("follow", None, "the person")],
        corridor_world(),
        history=_line(np.full(7, 1.5)),
        people={"person": walked},
        candidates=CONFIG,
    )


def test_a_followed_walker_gives_the_robot_a_trail_candidate(follow_graph):
    labels = follow_graph.variables["robot_path"].labels
    assert "trail@person" in labels
    standing = build_graph(
        [sdc("follow", None, "the person")],
        corridor_world(),
        history=_line(np.full(7, 1.5)),
        people={"person": _line(np.full(7, 6.0))},
        candidates=CONFIG,
    )
    assert "trail@person" not in standing.variables["robot_path"].labels
    avoided = build_graph(
        [sdc("avoid", None, "the person")],
        corridor_world(),
        history=_line(np.full(7, 1.5)),
        people={"person": _line(np.linspace(3.0, 7.8, 7))},
        candidates=CONFIG,
    )
    assert "trail@person" not in avoided.variables["robot_path"].labels


def test_the_trail_is_scored_against_each_continuation_with_its_own_states(follow_graph):
    variable = "person_path[person]"
    row, states = trail_row(follow_graph, variable)
    person = follow_graph.paths(variable)
    robot = follow_graph.paths("robot_path")
    assert robot.labels[row] == "trail@person" and states.shape[0] == len(person.labels)
    verb = next(f for f in follow_graph.factors if f.kind == "verb")
    table = follow_graph.log_table(verb)
    cells = np.moveaxis(table, verb.variables.index("robot_path"), 0)[row].reshape(-1)
    expected = follow(states, person.states, history_steps=robot.history_steps)
    np.testing.assert_allclose(cells, expected)
    # and each continuation's trailing states stay the gap behind it at the end
    ends = np.linalg.norm(states[:, -1] - person.states[:, -1], axis=-1)
    walking = [i for i, label in enumerate(person.labels) if label != "stay"]
    assert (ends[walking] <= TRAIL_GAP + 1.3).all()
