"""to_pgmpy: pgmpy's factor product equals exp(-cost) up to the per-factor constants."""

from __future__ import annotations

import functools
import itertools
import math

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.pgmpy_export import factor_offsets
from factorgraph_nl.models.registry import builtin_families
from factorgraph_nl.testing import corridor_world, joint_cost_table, random_graph, sdc


@pytest.fixture(scope="module", autouse=True)
def _geometric_families():
    # Learned models may have replaced the built-in names; these tests pin the geometric ones.
    with builtin_families():
        yield


pytest.importorskip("pgmpy")


def product_of(network):
    return functools.reduce(lambda a, b: a * b, network.get_factors())


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_product_equals_exp_minus_cost(seed) -> None:
    g = random_graph(np.random.default_rng(seed), variables=3, factors=4, infeasible=0.2)
    network = g.to_pgmpy()
    assert network.check_model()
    product = product_of(network)
    shift = sum(factor_offsets(g).values())
    costs = joint_cost_table(g)
    names = list(g.variables)
    for combo in itertools.product(*(range(v.size) for v in g.variables.values())):
        states = {n: g.variables[n].labels[i] for n, i in zip(names, combo, strict=True)}
        value = product.get_value(**states)
        expected = math.exp(-costs[combo] - shift) if np.isfinite(costs[combo]) else 0.0
        assert value == pytest.approx(expected, rel=1e-9, abs=1e-300)


def test_grounded_graph_exports_with_labels_as_state_names() -> None:
    g = build_graph(
        [sdc("follow", None, "the person"), sdc(None, "to", "the kitchen")],
        corridor_world(),
        history=[2.0, 1.0],
        people={"person": [[4.2, 1.0], [5.0, 1.0]]},
        candidates=CandidateConfig(depth=2, max_paths=8, horizon_seconds=15, max_person_paths=3),
    )
    network = g.to_pgmpy()
    assert set(network.nodes()) == set(g.variables)
    assert len(network.get_factors()) == len(g.factors)
    verb = next(
        f
        for f in network.get_factors()
        if "person_path[person]" in f.scope() and "robot_path" in f.scope()
    )
    assert verb.state_names["robot_path"] == list(g.variables["robot_path"].labels)
    shift = sum(factor_offsets(g).values())
    rng = np.random.default_rng(0)
    for _ in range(10):
        assignment = {n: int(rng.integers(v.size)) for n, v in g.variables.items()}
        labels = {n: g.variables[n].labels[i] for n, i in assignment.items()}
        value = math.prod(
            f.get_value(**{v: labels[v] for v in f.scope()}) for f in network.get_factors()
        )
        cost = g.cost(assignment)
        expected = math.exp(-cost - shift) if math.isfinite(cost) else 0.0
        assert value == pytest.approx(expected, rel=1e-9, abs=1e-300)
