"""The robot's "trail" candidate: a follower goes where the person went (factorgraph_nl.trail)."""

import numpy as np
import pytest

from factorgraph_nl.candidates import CandidateConfig
from factorgraph_nl.graph import GroundingGraph
from factorgraph_nl.models.verbs.follow import follow
from factorgraph_nl.testing import corridor_world, sdc
from factorgraph_nl.trail import (
    TRAIL_GAP,
    follow_states,
    trail_column,
    trail_walk,
)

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
    # by hand: 1.2 m a step while free; behind the stopped person it waits at 5.0 - 1.5
    np.testing.assert_allclose(states[0, :, 0], 1.2 * np.arange(1, 9))
    np.testing.assert_allclose(states[1, :, 0], [1.2, 2.4, 3.5, 3.5, 3.5, 3.5, 3.5, 3.5])


@pytest.fixture(scope="module")
def follow_graph():
    walked = _line(np.linspace(3.0, 7.8, 7))  # 0.8 m/s east, robot behind at x = 1.5
    return GroundingGraph.build(
        [sdc("follow", None, "the person")],
        corridor_world(),
        history=_line(np.full(7, 1.5)),
        people={"person": walked},
        candidates=CONFIG,
    )


def test_a_followed_walker_gives_the_robot_a_trail_candidate(follow_graph):
    labels = follow_graph.variables["robot_path"].labels
    assert "trail@person" in labels
    standing = GroundingGraph.build(
        [sdc("follow", None, "the person")],
        corridor_world(),
        history=_line(np.full(7, 1.5)),
        people={"person": _line(np.full(7, 6.0))},
        candidates=CONFIG,
    )
    assert "trail@person" not in standing.variables["robot_path"].labels
    avoided = GroundingGraph.build(
        [sdc("avoid", None, "the person")],
        corridor_world(),
        history=_line(np.full(7, 1.5)),
        people={"person": _line(np.linspace(3.0, 7.8, 7))},
        candidates=CONFIG,
    )
    assert "trail@person" not in avoided.variables["robot_path"].labels


def test_the_trail_is_scored_against_each_continuation_with_its_own_states(follow_graph):
    variable = "person_path[person]"
    row, states = trail_column(follow_graph, variable)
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
