"""Hypothesis properties of candidate generation on the corridor world."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from factorgraph_nl.candidates.breadth_first import (
    CandidateConfig,
    person_candidates,
    robot_candidates,
)
from factorgraph_nl.models.prior import occupancy_log_prior
from factorgraph_nl.testing import corridor_world
from factorgraph_nl.world.occupancy import not_occupied as _not_occupied

SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
points = st.one_of(
    st.tuples(st.floats(0.6, 19.6), st.floats(0.6, 1.6)),
    st.tuples(st.floats(9.6, 10.6), st.floats(2.0, 5.6)),
)
configs = st.builds(
    CandidateConfig,
    depth=st.integers(0, 4),
    max_paths=st.integers(1, 40),
    horizon_seconds=st.floats(2.0, 25.0),
    dt=st.sampled_from([0.5, 1.0]),
)


@SETTINGS
@given(points, configs)
def test_robot_candidates_are_timed_free_and_unique(start, config) -> None:
    world = corridor_world()
    xy = np.array(start)
    paths = robot_candidates(world.roadmap, xy[None], config)
    assert 1 <= len(paths) <= config.max_paths
    assert len(set(paths.labels)) == len(paths) and paths.labels[0] == "stay"
    assert np.allclose(paths.states[:, 0], xy)
    steps = np.linalg.norm(np.diff(paths.states, axis=1), axis=-1)
    assert steps.max(initial=0.0) <= config.robot_speed * config.dt + 1e-9
    free = occupancy_log_prior(paths.states, _not_occupied(world.map), world.map.resolution)
    assert np.all(free == 0.0)
    again = robot_candidates(world.roadmap, xy[None], config)
    assert again.labels == paths.labels and np.array_equal(again.states, paths.states)


@SETTINGS
@given(points, points)
def test_person_candidates_walk_at_a_persons_speed(before, now) -> None:
    world = corridor_world()
    config = CandidateConfig(horizon_seconds=10.0, max_person_paths=6)
    seen = np.array([before, now])
    paths = person_candidates(world.roadmap, seen, config)
    assert 1 <= len(paths) <= 6 and paths.labels[0] == "stay"
    future = paths.states[:, paths.history_steps - 1 :]
    steps = np.linalg.norm(np.diff(future, axis=1), axis=-1)
    assert steps.max(initial=0.0) <= config.person_speed * config.dt + 1e-9
    assert np.array_equal(paths.states[:, :2], np.broadcast_to(seen, (len(paths), 2, 2)))
