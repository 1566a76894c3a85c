"""The shared-work table computations give exactly what the one-pair-at-a-time ones give.

Each speed-up (verb features per path pair, relation scores per distinct piece, the
axis-aligned occupancy test) is checked against a direct reference on the real Willow map
with the learned models, and tables must not depend on what was cached before.
"""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.factors import _verb_scores
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.models.learned import current_variant, use_models
from factorgraph_nl.models.registry import lookup
from factorgraph_nl.testing import sdc
from factorgraph_nl.world.occupancy import not_occupied as _not_occupied
from factorgraph_nl.world.paths import distinct_pieces as _distinct_pieces


@pytest.fixture(scope="module", autouse=True)
def _learned_models():
    before = current_variant()
    use_models("shipped")
    yield
    use_models(before)


@pytest.fixture(scope="module")
def world():
    from factorgraph_nl.world import load_world

    return load_world("willow")


@pytest.fixture(scope="module")
def graph(world) -> GroundingGraph:
    sdcs = [sdc("follow", None, "the person"), sdc(None, "to", "the kitchen")]
    robot = world.roadmap.free_point_in(world.places.place("lounge"))
    person = world.roadmap.free_point_in(world.places.place("elevators"))
    config = CandidateConfig(depth=6, max_paths=150, horizon_seconds=20, max_person_paths=5)
    return build_graph(sdcs, world, history=robot, people={"person": [person]}, candidates=config)


def _fresh(graph: GroundingGraph) -> GroundingGraph:
    return graph.with_candidates(robot=graph.paths("robot_path"))


def test_verb_pairs_equal_the_pairs_spelled_out(graph):
    family = lookup("verb", "follow")
    robot = graph.paths("robot_path").states
    person = graph.paths("person_path[person]").states
    a, b = len(robot), len(person)
    context = graph.family_context
    spelled = family(np.repeat(robot, b, axis=0), np.tile(person, (a, 1, 1)), **context)
    you, someone = graph.entities["you"], graph.entities["person"]
    shared, axes = _verb_scores(graph, family, you, someone)
    assert axes == ("robot_path", "person_path[person]")
    np.testing.assert_array_equal(shared, np.asarray(spelled).reshape(a, b))


def test_relation_scores_per_distinct_piece_equal_scoring_every_piece(graph):
    factor = next(f for f in graph.factors if f.kind == "relation")
    table = _fresh(graph).log_table(factor)
    paths = graph.paths("robot_path")
    family = lookup("relation", factor.family)
    region = graph.entities["kitchen"].region
    n, s, k, _ = paths.segments.shape
    every = np.asarray(family(paths.segments.reshape(n * s, k, 2), region), float).reshape(n, s)
    expected = np.where(paths.segment_valid, every, -np.inf).T  # (segment, robot_path)
    np.testing.assert_allclose(table[0, 0], expected, rtol=0, atol=1e-12)
    assert np.array_equal(np.isinf(table[0, 0]), np.isinf(expected))


def test_tables_do_not_depend_on_warm_caches(graph, world):
    cold = _fresh(graph).tables()
    for _ in range(2):  # warms the visibility pair cache and every lazy structure
        _fresh(graph).tables()
    warm = _fresh(graph).tables()
    assert cold.keys() == warm.keys()
    for name in cold:
        np.testing.assert_array_equal(cold[name], warm[name])
    # A batch of other candidates first does not change them either.
    _fresh(graph).with_candidates(robot=graph.paths("robot_path").select([3, 1])).tables()
    again = _fresh(graph).tables()
    for name in cold:
        np.testing.assert_array_equal(cold[name], again[name])


def test_distinct_pieces_map_every_valid_piece_back():
    rng = np.random.default_rng(0)
    base = rng.normal(size=(3, 4, 2))
    pieces = base[rng.integers(0, 3, size=(5, 6))]  # (5, 6, 4, 2), many repeats
    valid = rng.random((5, 6)) < 0.7
    distinct, where = _distinct_pieces(pieces, valid)
    assert len(distinct) <= 3
    assert np.all((where >= 0) == valid)
    np.testing.assert_array_equal(distinct[where[valid]], pieces[valid])


def test_axis_aligned_occupancy_test_matches_world_to_cell(world):
    occupancy = world.map
    grid = occupancy.grid
    rng = np.random.default_rng(1)
    xmin, xmax, ymin, ymax = occupancy.extent()
    xy = rng.uniform([xmin - 2, ymin - 2], [xmax + 2, ymax + 2], size=(5000, 2))
    rc = occupancy.world_to_cell(xy)
    inside = occupancy.in_bounds(xy)
    rows = np.clip(rc[:, 0], 0, grid.shape[0] - 1)
    cols = np.clip(rc[:, 1], 0, grid.shape[1] - 1)
    expected = inside & (grid[rows, cols] < 65)
    np.testing.assert_array_equal(_not_occupied(occupancy)(xy), expected)
    np.testing.assert_array_equal(
        _not_occupied(occupancy)(xy.reshape(50, 100, 2)), expected.reshape(50, 100)
    )


def test_prior_tested_per_distinct_step_equals_the_prior_on_every_path(graph):
    from factorgraph_nl.models.prior import robot_path_log_prior

    factor = next(f for f in graph.factors if f.name == "prior.robot_path")
    paths = graph.paths("robot_path")
    world = graph.world
    expected = robot_path_log_prior(
        paths.states,
        history_steps=paths.history_steps,
        dt=paths.dt,
        speed=graph.config.robot_speed,
        is_free=_not_occupied(world.map),
        spacing=world.map.resolution,
        pieces=(paths.segments, paths.segment_valid, paths.pathlets),
    )
    np.testing.assert_array_equal(_fresh(graph).log_table(factor), expected)


def test_occupancy_per_distinct_step_finds_a_wall_on_any_step():
    from factorgraph_nl.models.prior import occupancy_by_step as _occupancy_by_step
    from factorgraph_nl.models.prior import occupancy_log_prior

    def wall(xy):
        return ~((xy[..., 0] > 2.4) & (xy[..., 0] < 2.6) & (xy[..., 1] < 1.0))

    rng = np.random.default_rng(2)
    shared = np.cumsum(rng.uniform(0, 0.6, (4, 2)), axis=0)
    tails = np.cumsum(rng.uniform(-0.6, 0.6, (30, 6, 2)), axis=1) + shared[-1]
    states = np.concatenate([np.broadcast_to(shared, (30, 4, 2)), tails], axis=1)
    expected = occupancy_log_prior(states, wall, 0.1)
    assert np.isinf(expected).any() and np.isfinite(expected).any()
    np.testing.assert_array_equal(_occupancy_by_step(states, wall, 0.1), expected)


def test_tables_do_not_depend_on_the_order_factors_are_computed_in(world):
    # Shared per-graph work (verb slots, distinct pieces) must not leak between factors.
    sdcs = [sdc("go", "to", "the kitchen"), sdc("follow", None, "the person")]
    sdcs.append(sdc("go", "to", "the lounge"))
    robot = world.roadmap.free_point_in(world.places.place("lounge"))
    person = world.roadmap.free_point_in(world.places.place("elevators"))
    config = CandidateConfig(depth=5, max_paths=80, horizon_seconds=15, max_person_paths=4)
    graph = build_graph(sdcs, world, history=robot, people={"person": [person]}, candidates=config)
    forward = _fresh(graph)
    backward = _fresh(graph)
    first = {f.name: forward.log_table(f) for f in forward.factors}
    second = {f.name: backward.log_table(f) for f in reversed(backward.factors)}
    for name in first:
        np.testing.assert_array_equal(first[name], second[name])
    lone = _fresh(graph)
    verb = next(f for f in lone.factors if f.name == "sdc2.verb")
    np.testing.assert_array_equal(lone.log_table(verb), first["sdc2.verb"])
