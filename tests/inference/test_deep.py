"""Beam search and max-product on built graphs: deeper candidates, exactness where claimed."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.inference import _pathlets
from factorgraph_nl.inference._chain import decomposable_sdcs, solve_chain
from factorgraph_nl.inference.beam import BeamSearch
from factorgraph_nl.inference.enumerate import Enumerate
from factorgraph_nl.inference.max_product import MaxProduct
from factorgraph_nl.inference.registry import Budget, collect_stats
from factorgraph_nl.testing import corridor_world, sdc
from factorgraph_nl.world.paths import with_future

CONFIG = CandidateConfig(depth=6, max_paths=400, horizon_seconds=16, max_person_paths=3)


@pytest.fixture(scope="module")
def go_graph() -> GroundingGraph:
    return build_graph(
        [sdc("go", "to", "the lounge"), sdc("go", "to", "the kitchen")],
        corridor_world(),
        history=[3.0, 1.0],
        candidates=CONFIG,
    )


@pytest.fixture(scope="module")
def follow_graph() -> GroundingGraph:
    return build_graph(
        [sdc("follow", None, "the person"), sdc("go", "to", "the kitchen")],
        corridor_world(),
        history=[3.0, 1.0],
        people={"person": [[6.0, 1.0], [6.8, 1.0]]},
        candidates=CONFIG,
    )


def test_beam_without_extension_is_exact_over_the_graphs_candidates(follow_graph) -> None:
    plan = BeamSearch(variable_width=10_000, extend=False).plan(follow_graph)
    assert plan.cost == pytest.approx(Enumerate().plan(follow_graph).cost, abs=1e-9)


def test_beam_finds_at_least_enumerations_optimum(follow_graph) -> None:
    # The corridor is small: a wide beam visits every path the BFS enumerates.
    deep = BeamSearch(width=400, depth=6).plan(follow_graph)
    assert deep.cost <= Enumerate().plan(follow_graph).cost + 1e-9


def _line(xs) -> np.ndarray:
    return np.c_[xs, np.ones(len(xs))]


@pytest.mark.parametrize("width", [1, 2, 32])
def test_beam_scores_the_graphs_trail_candidate(width) -> None:
    # A walker followed from behind: the trail (built, not grown) is the best plan, and
    # even the narrowest beam, which never grows a path that keeps behind them, finds it.
    graph = build_graph(
        [sdc("follow", None, "the person")],
        corridor_world(),
        history=_line(np.full(7, 1.5)),
        people={"person": _line(np.linspace(3.0, 7.8, 7))},
        candidates=CONFIG,
    )
    best = Enumerate().plan(graph)
    assert best.assignment["robot_path"] == "trail@person"
    plan = BeamSearch(width=width, depth=4).plan(graph)
    assert plan.assignment["robot_path"] == "trail@person"
    assert plan.cost == pytest.approx(best.cost, abs=1e-9)


def test_constructed_candidates_keep_their_states_at_any_depth(follow_graph) -> None:
    # A hand-built "wait, then go" candidate, as the controller's yielder adds them.
    robot = follow_graph.evidence.robot
    stay = robot.select([0])  # "stay": its states are a wait in place
    waiting = with_future(stay, stay.future)  # timed by hand: flagged retimed
    # A backend finds them by the flag, not by the name: a look-alike label is not one.
    extra = robot.concat(waiting, labels=("wait@7",)).concat(stay, labels=("yield@8",))
    graph = follow_graph.with_candidates(robot=extra)
    found = _pathlets.constructed(graph, depth=12)
    assert found.labels == ("wait@7",) and found.depth == 12
    np.testing.assert_array_equal(found.states, waiting.states)
    assert not found.segment_valid[:, :12].any() and found.segment_valid[:, 12].all()
    assert _pathlets.constructed(follow_graph, depth=12) is None


@pytest.mark.parametrize("width", [2, 3, 400])
def test_batching_levels_changes_nothing_but_the_number_of_scoring_calls(
    go_graph, follow_graph, width
) -> None:
    # Width 400 keeps every level whole (one batch); widths 2 and 3 cut most levels.
    for graph in (go_graph, follow_graph):
        batched = BeamSearch(width=width, depth=8).plan(graph)
        level_by_level = BeamSearch(width=width, depth=8, batch_levels=False).plan(graph)
        assert batched.cost == level_by_level.cost
        assert batched.assignment == level_by_level.assignment
        assert np.array_equal(batched.robot_states, level_by_level.robot_states)


def test_beam_honours_a_candidate_budget(follow_graph) -> None:
    pairs = follow_graph.variables["person_path[person]"].size
    with collect_stats() as stats:
        BeamSearch(width=4, depth=20).plan(follow_graph, budget=Budget(max_candidates=12 * pairs))
    assert stats.candidates <= 12 * pairs + 2 * pairs  # the last level may add "stay"


def test_plans_over_own_candidates_are_consistent(follow_graph) -> None:
    for backend in (BeamSearch(width=8, depth=8), MaxProduct(horizon=8)):
        plan = backend.plan(follow_graph)
        assert plan.cost == pytest.approx(sum(plan.factor_costs.values()))
        assert plan.robot_states.shape == follow_graph.paths("robot_path").future.shape[1:]


def test_max_product_plans_when_nothing_decomposes() -> None:
    g = build_graph(
        [sdc("follow", None, "the person")],
        corridor_world(),
        history=[3.0, 1.0],
        people={"person": [[6.0, 1.0], [7.0, 1.0], [8.0, 1.0]]},
        candidates=CandidateConfig(depth=2, max_paths=10, horizon_seconds=8),
    )
    assert not decomposable_sdcs(g) and MaxProduct().can_run(g) is True
    plan = MaxProduct().plan(g)
    assert plan.cost <= Enumerate().plan(g).cost + 1e-9
    assert plan.cost == pytest.approx(sum(plan.factor_costs.values()))


def _chain_objective(graph, path, sdcs) -> float:
    """Independent reference: min over grounding each SDC on one piece, plus U-turns."""
    from factorgraph_nl.inference._chain import _grounding_costs, _pieces

    polys = list(path.parts[1:]) if len(path.parts) > len(path.pieces) else list(path.parts)
    first = _pathlets.to_path_set(graph, [path], 1).segments[1, 0]
    rest = _pieces([p for p in polys[1:]], graph.config.segment_points) if len(polys) > 1 else None
    pieces = np.concatenate([first[None], rest]) if rest is not None else first[None]
    costs = _grounding_costs(graph, sdcs, pieces)
    uturns = sum(3.0 for a, b in zip(path.pieces, path.pieces[1:], strict=False) if a[0] == b[0])
    return float(sum(costs[i].min() for i in range(len(sdcs)))) + uturns


def test_chain_dp_is_exact_for_its_objective(go_graph) -> None:
    """The chain's best all-grounded cost equals brute force over every pathlet sequence."""
    sdcs = decomposable_sdcs(go_graph)
    assert sdcs == [0, 1]
    horizon = 4
    chain = solve_chain(go_graph, sdcs, horizon=horizon)
    dp_best = min(float(t[:, chain.full_mask].min()) for t in chain.cost)
    # Brute force: every path of up to `horizon` moves (grown with the same rules).
    limit = _pathlets.reach(go_graph)
    frontier = [p for p in _pathlets.roots(go_graph) if p.pieces]
    every = list(frontier)
    for _ in range(horizon):
        grown = []
        for p in frontier:
            if _pathlets.path_length(p) < limit:
                grown += _pathlets.extend(go_graph, p)
        every += grown
        frontier = grown
    brute = min(_chain_objective(go_graph, p, sdcs) for p in every)
    assert dp_best == pytest.approx(brute, abs=1e-9)


def test_max_product_error_is_bounded_on_small_graphs(go_graph, follow_graph) -> None:
    """Against enumeration of every BFS path: never worse by more than 0.5 nats here."""
    for graph in (go_graph, follow_graph):
        exact = Enumerate().plan(graph).cost
        approx = MaxProduct(horizon=8, rescore=200).plan(graph).cost
        assert approx <= exact + 0.5


def test_max_product_on_a_fully_decomposable_command_matches_enumeration(go_graph) -> None:
    assert MaxProduct(horizon=8).plan(go_graph).cost <= Enumerate().plan(go_graph).cost + 1e-9


def test_brute_force_reference_helper_sanity(go_graph) -> None:
    sizes = [range(v.size) for v in go_graph.variables.values()]
    assert len(list(itertools.islice(itertools.product(*sizes), 3))) == 3


def test_chain_paths_are_the_candidates_construction(follow_graph) -> None:
    """A chain path equals the same pathlets grown with candidates.extend_prefix."""
    chain = solve_chain(follow_graph, decomposable_sdcs(follow_graph), horizon=5)
    for depth, state, mask in chain.best_states(10):
        path = chain.path(follow_graph, depth, state, mask)
        grown = next(
            r for r in _pathlets.roots(follow_graph) if r.pieces == path.pieces[:1] or not r.pieces
        )
        for piece in path.pieces[len(grown.pieces) :]:
            grown = next(c for c in _pathlets.extend(follow_graph, grown) if c.pieces[-1] == piece)
        assert grown.pieces == path.pieces and grown.tip == path.tip
        assert np.allclose(grown.ends, path.ends)
        a = _pathlets.to_path_set(follow_graph, [grown], 6).states
        b = _pathlets.to_path_set(follow_graph, [path], 6).states
        assert np.array_equal(a, b)


@pytest.mark.parametrize("sdcs", [[0], [1]])
def test_backends_on_a_subgraph_keep_its_variables(follow_graph, sdcs) -> None:
    """Alg. 2 plans with SDC_1..c only: plans must be over exactly those variables."""
    from factorgraph_nl.inference.registry import can_run, get_backend

    sub = follow_graph.subgraph(sdcs)
    best = Enumerate().plan(sub).cost
    for name in ("enumerate", "beam", "max_product"):
        backend = get_backend(name)
        if not can_run(backend, sub)[0]:
            continue
        plan = backend.plan(sub, budget=Budget(max_candidates=10_000))
        assert set(plan.assignment) == set(sub.variables)
        if name == "enumerate":
            assert plan.cost == pytest.approx(best, abs=1e-9)
