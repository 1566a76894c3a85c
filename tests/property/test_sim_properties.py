"""Properties of the simulation substrate: polyline walking, robot speed, judge invariances."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from factorgraph_nl.sim.geometry import advance, polyline_length
from factorgraph_nl.sim.judge import Motion, judge
from factorgraph_nl.sim.regions import Region
from factorgraph_nl.sim.robot import Robot

coordinate = st.floats(-50, 50, allow_nan=False, allow_infinity=False)
polylines = st.lists(st.tuples(coordinate, coordinate), min_size=2, max_size=8).map(
    lambda points: np.array(points, dtype=float)
)


@settings(max_examples=60, deadline=None)
@given(polylines, st.floats(0, 200, allow_nan=False))
def test_advance_consumes_exactly_the_distance(points: np.ndarray, distance: float) -> None:
    here, rest = advance(points, distance)
    total = polyline_length(points)
    assert np.isclose(polyline_length(rest), max(total - distance, 0.0), atol=1e-6)
    assert np.allclose(rest[0], here) and np.allclose(rest[-1], points[-1])


@settings(max_examples=40, deadline=None)
@given(polylines, st.floats(0.05, 1.0))
def test_robot_never_exceeds_top_speed_and_ends_at_the_goal(points: np.ndarray, dt: float) -> None:
    robot = Robot(points[0], lambda p: np.ones(len(p), dtype=bool))
    previous = robot.xy.copy()
    for _ in range(int(np.ceil(polyline_length(points) / (1.2 * dt))) + 2):
        robot.achieve_state(points, dt)
        assert np.linalg.norm(robot.xy - previous) <= 1.2 * dt + 1e-9
        previous = robot.xy.copy()
    assert np.allclose(robot.xy, points[-1])


@settings(max_examples=40, deadline=None)
@given(st.floats(-20, 20), st.floats(-20, 20), st.integers(5, 25))
def test_judging_is_translation_invariant(dx: float, dy: float, end: int) -> None:
    t = np.arange(21.0)
    robot = np.stack([t * (end + 0.5) / 20, 0 * t], axis=1)  # ends at end + 0.5, off the rim
    go = [{"figure": "you", "verb": "go", "relation": "to", "landmark": "the spot"}]
    shift = np.array([dx, dy])
    spot = Region.disc("spot", (15.0, 0.0), 1.0)
    here = judge(Motion(t, robot), go, {"spot": spot})
    moved_spot = Region.disc("spot", shift + np.array([15.0, 0.0]), 1.0)
    moved = judge(Motion(t, robot + shift), go, {"spot": moved_spot})
    assert here.ok == moved.ok == (abs(end + 0.5 - 15.0) <= 1.0)
    assert here.clauses[0].satisfied_step == moved.clauses[0].satisfied_step
