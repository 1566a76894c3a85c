"""The pruned vectorised search and pgmpy's two MAP routes, against brute force."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from factorgraph_nl.errors import BackendError
from factorgraph_nl.graph.factors import TableFactor
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.graph.pgmpy_export import to_pgmpy
from factorgraph_nl.graph.variables import Variable
from factorgraph_nl.inference._scoring import state_costs
from factorgraph_nl.inference.enumerate import Enumerate
from factorgraph_nl.inference.pgmpy import PgmpyBP, map_indices, solve_network
from factorgraph_nl.testing import check_backend, example_graph


def _graph(seed: int) -> GroundingGraph:
    """Two state variables; Φ groups that read one, both or neither; an unread Φ variable."""
    rng = np.random.default_rng(seed)
    sizes = {"robot": 4, "person": 3, "a": 2, "b": 3, "c": 2, "lonely": 2}
    kinds = {"robot": "state", "person": "state"}
    variables = [
        Variable(n, kinds.get(n, "correspondence"), tuple(f"{n}{i}" for i in range(s)))
        for n, s in sizes.items()
    ]
    scopes = [
        ("a", "robot"),  # a relation: one Φ group on the robot only
        ("person", "b", "robot"),  # a verb: both movers, axes out of order
        ("b",),
        ("c",),  # a group on no state variable
        ("robot",),
        ("person",),
    ]
    factors = []
    for i, scope in enumerate(scopes):
        table = rng.uniform(-4.0, 0.0, size=tuple(sizes[v] for v in scope))
        table[rng.random(table.shape) < 0.15] = -np.inf
        factors.append(TableFactor(f"f{i}", "verb", None, scope, table=table))
    return GroundingGraph(variables, factors)


def _brute_total(graph: GroundingGraph) -> np.ndarray:
    """Per joint state, the minimum over every Φ assignment of the summed factor costs."""
    states = [v for v, var in graph.variables.items() if var.kind == "state"]
    corr = [v for v in graph.variables if v not in states]
    total = np.full(tuple(graph.variables[v].size for v in states), np.inf)
    for s in itertools.product(*(range(graph.variables[v].size) for v in states)):
        for c in itertools.product(*(range(graph.variables[v].size) for v in corr)):
            at = dict(zip(states + corr, s + c, strict=True))
            cost = -sum(
                float(graph.log_table(f)[tuple(at[v] for v in f.variables)]) for f in graph.factors
            )
            total[s] = min(total[s], cost)
    return total


@pytest.mark.parametrize("seed", range(6))
def test_state_costs_equal_brute_force_per_joint_state(seed: int) -> None:
    graph = _graph(seed)
    scored = state_costs(graph)
    expected = _brute_total(graph)
    assert scored.total.shape == expected.shape
    finite = np.isfinite(expected)
    assert np.array_equal(np.isfinite(scored.total), finite)
    assert np.allclose(scored.total[finite], expected[finite], atol=1e-9)
    # The Φ recovered for the best state costs what the total says.
    assignment = scored.argmin()
    assert graph.cost(assignment) == pytest.approx(expected.min(), abs=1e-9)
    assert sorted(assignment) == sorted(graph.variables)


def test_a_resized_graph_reuses_the_structure_and_stays_exact() -> None:
    graph = example_graph()
    first = Enumerate().plan(graph)
    assert first.cost == pytest.approx(graph.best_plan_exhaustive().cost, abs=1e-9)
    # Same factors, fewer robot candidates: the compiled bookkeeping must not assume sizes.
    fewer = graph.with_candidates(robot=graph.paths("robot_path").select([3, 7, 1]))
    assert fewer.factors is graph.factors
    assert Enumerate().plan(fewer).cost == pytest.approx(
        fewer.best_plan_exhaustive().cost, abs=1e-9
    )


def test_variable_elimination_route_conforms() -> None:
    report = check_backend(PgmpyBP(method="variable_elimination"), n_graphs=20, seed=0)
    assert report.ran >= 10 and report.max_error <= 1e-9


@pytest.mark.parametrize("method", ["belief_propagation", "variable_elimination"])
def test_map_indices_reach_the_exhaustive_optimum(method: str) -> None:
    for seed in range(3):
        graph = _graph(seed)
        indices = map_indices(graph, method)
        assert sorted(indices) == sorted(graph.variables)
        assert graph.cost(indices) == pytest.approx(graph.best_plan_exhaustive().cost, abs=1e-9)


def test_solve_network_reads_named_states_back_as_indices() -> None:
    graph = example_graph()
    named, plain = solve_network(to_pgmpy(graph)), solve_network(to_pgmpy(graph, state_names=False))
    assert all(isinstance(v, int) for v in named.values())
    assert graph.cost({**{v: 0 for v in graph.variables}, **named}) == pytest.approx(
        graph.cost({**{v: 0 for v in graph.variables}, **plain}), abs=1e-9
    )


def test_integer_export_keeps_the_rescaled_tables() -> None:
    graph = example_graph()
    # Two factors may share a scope (the robot's prior and its clearance from people), so
    # the exported factors are matched to the graph's by order, which the export keeps.
    for factor, named, plain in zip(
        graph.factors,
        to_pgmpy(graph).get_factors(),
        to_pgmpy(graph, state_names=False).get_factors(),
        strict=True,
    ):
        assert np.array_equal(named.values, plain.values)
        assert named.scope() == plain.scope() == list(factor.variables)
        assert plain.state_names[plain.scope()[0]][0] == 0
        table = graph.log_table(factor)
        assert math.isclose(float(plain.values.max()), 1.0)
        with np.errstate(divide="ignore"):  # exp(-inf) exported as 0
            assert np.allclose(np.log(plain.values), table - table.max())


def test_an_unknown_pgmpy_method_is_a_backend_error() -> None:
    with pytest.raises(BackendError, match="unknown pgmpy MAP method"):
        PgmpyBP(method="gibbs")
    with pytest.raises(BackendError):
        map_indices(example_graph(), "gibbs")
