"""Breadth-first candidate paths on the synthetic corridor world."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import (
    CandidateConfig,
    person_candidates,
    robot_candidates,
)
from factorgraph_nl.errors import GraphError
from factorgraph_nl.testing import corridor_world
from factorgraph_nl.world.paths import PathSet, arc_lengths, resample_polylines

CONFIG = CandidateConfig(depth=3, max_paths=30, horizon_seconds=20.0, dt=1.0)
START = np.array([2.0, 1.0])


@pytest.fixture(scope="module")
def world():
    return corridor_world()


@pytest.fixture(scope="module")
def paths(world) -> PathSet:
    return robot_candidates(world.roadmap, START[None], CONFIG)


def test_stay_comes_first_and_stays(paths) -> None:
    assert paths.labels[0] == "stay"
    assert np.all(paths.states[0] == START)


def test_every_path_starts_at_the_robot(paths) -> None:
    assert paths.states.shape == (len(paths), 1 + CONFIG.future_steps, 2)
    assert np.allclose(paths.states[:, paths.history_steps - 1], START)


def test_speed_limit_and_free_space(paths, world) -> None:
    steps = np.linalg.norm(np.diff(paths.states, axis=1), axis=-1)
    assert steps.max() <= CONFIG.robot_speed * CONFIG.dt + 1e-9
    assert world.map.is_free(paths.states.reshape(-1, 2)).all()


def test_paths_reach_both_ends_of_the_corridor(paths, world) -> None:
    kitchen = world.places.place("kitchen")
    lounge = world.places.place("lounge")
    ends = paths.states[:, -1]
    assert kitchen.contains(ends).any()
    assert lounge.contains(ends).any()


def test_budget_is_respected_and_search_is_deterministic(world) -> None:
    small = CandidateConfig(depth=3, max_paths=5, horizon_seconds=20.0)
    first = robot_candidates(world.roadmap, START[None], small)
    again = robot_candidates(world.roadmap, START[None], small)
    assert len(first) <= 5
    assert first.labels == again.labels
    assert np.array_equal(first.states, again.states)


def test_history_is_prepended(world) -> None:
    history = np.array([[0.8, 1.0], [1.4, 1.0], [2.0, 1.0]])
    ps = robot_candidates(world.roadmap, history, CONFIG)
    assert ps.history_steps == 3
    assert np.array_equal(ps.states[:, :3], np.broadcast_to(history, (len(ps), 3, 2)))


def test_segments_cover_the_path(paths) -> None:
    moving = [i for i, label in enumerate(paths.labels) if label != "stay"]
    for i in moving:
        # piece 0 starts at the robot; the whole piece runs from the first to the last state
        assert paths.segment_valid[i, 0]
        assert np.allclose(paths.segments[i, 0, 0], START)
        assert np.allclose(paths.segments[i, -1, -1], paths.states[i, -1])
    assert not paths.segment_valid[0, :-1].any()  # "stay" has no pathlet pieces
    assert paths.segment_valid[:, -1].all()


def test_pathlet_ids_match_labels(paths) -> None:
    for label, ids in zip(paths.labels[1:], paths.pathlets[1:], strict=True):
        from_label = [int(part[1:]) for part in label.split(",")]
        assert ids[: len(from_label)].tolist() == from_label
        assert (ids[len(from_label) :] == -1).all()


def test_person_candidates_head_the_way_they_walk(world) -> None:
    seen = np.array([[5.0, 1.0], [5.8, 1.0], [6.6, 1.0]])
    ps = person_candidates(world.roadmap, seen, CONFIG)
    assert ps.labels[0] == "stay"
    assert 2 <= len(ps) <= CONFIG.max_person_paths
    first_move = ps.states[1, ps.history_steps] - seen[-1]
    assert first_move[0] > 0  # eastwards, as observed
    steps = np.linalg.norm(np.diff(ps.states[:, ps.history_steps - 1 :], axis=1), axis=-1)
    assert steps.max() <= CONFIG.person_speed * CONFIG.dt + 1e-9


def test_resample_polylines_matches_numpy_interp() -> None:
    rng = np.random.default_rng(0)
    poly = np.cumsum(rng.uniform(0, 1, size=(3, 7, 2)), axis=1)
    cum = arc_lengths(poly)
    query = rng.uniform(0, cum[:, -1:], size=(3, 5))
    got = resample_polylines(poly, cum, query)
    for n in range(3):
        for d in range(2):
            assert np.allclose(got[n, :, d], np.interp(query[n], cum[n], poly[n, :, d]))


def test_bad_config_is_one_line() -> None:
    with pytest.raises(GraphError, match="dt must be positive"):
        CandidateConfig(dt=-1)


def test_prefix_primitives_rebuild_the_search(world) -> None:
    from factorgraph_nl.candidates.breadth_first import (
        extend_prefix,
        prefixes_to_path_set,
        start_prefixes,
    )

    roots = [p for p in start_prefixes(world.roadmap, START) if p.pieces]
    grown = [child for p in roots for child in extend_prefix(world.roadmap, p)]
    mine = prefixes_to_path_set(
        roots + grown, START, START[None], CONFIG.robot_speed, CONFIG.depth + 1, CONFIG
    )
    searched = robot_candidates(world.roadmap, START[None], CONFIG)
    for label in mine.labels:
        i, j = mine.labels.index(label), searched.labels.index(label)
        assert np.array_equal(mine.states[i], searched.states[j])


def test_grouped_goal_variants_are_each_groups_own(world) -> None:
    from factorgraph_nl.candidates.breadth_first import (
        extend_prefix,
        prefixes_to_path_set,
        start_prefixes,
    )
    from factorgraph_nl.candidates.goals import Goal

    roots = [p for p in start_prefixes(world.roadmap, START) if p.pieces]
    grown = [child for p in roots for child in extend_prefix(world.roadmap, p)]
    # The first pathlets end short of (15, 1): alone, they reach it by a roadmap route.
    goals = [Goal("far", (15.0, 1.0)), Goal("near", (9.0, 1.0))]

    def build(paths, groups=None):
        return prefixes_to_path_set(
            paths, START, START[None], CONFIG.robot_speed, CONFIG.depth + 1, CONFIG,
            goals=goals, segment_is_free=world.roadmap.segment_is_free,
            route=world.roadmap.route, groups=groups,
        )  # fmt: skip

    together = build(roots + grown, groups=[len(roots), len(grown)])
    alone = [build(roots), build(grown)]
    expected: dict[str, np.ndarray] = {}
    for part in alone:
        for label, states in zip(part.labels, part.states, strict=True):
            expected.setdefault(label, states)
    assert sorted(together.labels) == sorted(expected)  # the union, each variant once
    for label, states in zip(together.labels, together.states, strict=True):
        assert np.array_equal(states, expected[label])
    assert "~@far" in together.labels  # the first group's own variant
    assert "~@far" not in build(roots + grown).labels  # one group: a pathlet reaches it
