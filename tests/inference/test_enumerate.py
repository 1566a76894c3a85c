"""Enumeration (Alg. 1) on built graphs: vectorised == per-candidate loop == brute force."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.inference.enumerate import Enumerate, alg1_loop
from factorgraph_nl.inference.registry import Budget, collect_stats
from factorgraph_nl.testing import corridor_world, example_graph, sdc


@pytest.fixture(scope="module")
def two_sdc_graph() -> GroundingGraph:
    return build_graph(
        [sdc("follow", None, "the person"), sdc("go", "to", "the lounge")],
        corridor_world(),
        history=[3.0, 1.0],
        people={"person": [[6.0, 1.0], [6.8, 1.0]]},
        candidates=CandidateConfig(depth=3, max_paths=25, horizon_seconds=12, max_person_paths=4),
    )


def _brute_force(graph: GroundingGraph) -> float:
    sizes = [range(v.size) for v in graph.variables.values()]
    return min(
        graph.cost(dict(zip(graph.variables, a, strict=True))) for a in itertools.product(*sizes)
    )


def test_enumerate_equals_brute_force_over_every_assignment(two_sdc_graph) -> None:
    assert Enumerate().plan(two_sdc_graph).cost == pytest.approx(
        _brute_force(two_sdc_graph), abs=1e-9
    )


def test_alg1_loop_reaches_the_same_optimum(two_sdc_graph) -> None:
    loop, fast = alg1_loop(two_sdc_graph), Enumerate().plan(two_sdc_graph)
    assert abs(loop.cost - fast.cost) <= 1e-9
    assert loop.cost == pytest.approx(math.fsum(loop.factor_costs.values()))


def test_candidate_budget_scores_breadth_first_prefix(two_sdc_graph) -> None:
    g = two_sdc_graph
    pairs = g.variables["person_path[person]"].size
    with collect_stats() as stats:
        plan = Enumerate().plan(g, budget=Budget(max_candidates=3 * pairs))
    assert stats.candidates == 3 * pairs
    assert g.variables["robot_path"].labels.index(plan.assignment["robot_path"]) < 3
    # The best over the first three robot paths, computed independently.
    best = min(
        g.cost({**a, "robot_path": r})
        for r in range(3)
        for a in [
            dict(zip(g.variables, values, strict=True))
            for values in itertools.product(*[range(v.size) for v in g.variables.values()])
        ]
    )
    assert plan.cost == pytest.approx(best, abs=1e-9)


def test_time_budget_returns_a_valid_plan() -> None:
    g = example_graph()
    plan = Enumerate().plan(g, budget=Budget(max_seconds=1e-6))
    assert plan.assignment["robot_path"] in g.variables["robot_path"].labels
    assert np.asarray(plan.robot_states).shape[1] == 2


def test_can_run_refuses_huge_joint_spaces() -> None:
    reason = Enumerate(max_joint_states=2).can_run(example_graph())
    assert isinstance(reason, str) and "limit is 2" in reason


def test_budgeted_plan_indices_point_into_the_full_graph(two_sdc_graph) -> None:
    g = two_sdc_graph
    pairs = g.variables["person_path[person]"].size
    plan = Enumerate().plan(g, budget=Budget(max_candidates=5 * pairs))
    for name, label in plan.assignment.items():
        assert g.variables[name].labels[plan.indices[name]] == label
    assert plan.cost == g.cost(dict(plan.assignment))
