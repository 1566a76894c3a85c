"""The reference backend: pgmpy's MAP inference on the exported graph (docs/inference.md).

The graph is exported with :func:`~factorgraph_nl.graph.pgmpy_export.to_pgmpy` (a
``DiscreteMarkovNetwork``, each factor rescaled so its largest entry is 1; integer
states, which halves the export) and each connected component is solved with one of
pgmpy's two MAP routes (``method``):

- ``"belief_propagation"`` (the default): ``BeliefPropagation(model).map_query``
  calibrates a junction tree with max-product in linear space. Its calibration test
  uses ``atol=1e-8``, so it silently returns wrong MAP answers once the best
  assignment's probability falls below about 1e-9;
- ``"variable_elimination"``: ``VariableElimination(model).map_query`` over every
  variable multiplies all factors into the joint table and takes its argmax: no
  convergence test (exact until the best probability underflows, near exp(-700)), but
  memory grows with the product of all domain sizes.

On the graphs of this package (a few state variables with hundreds of candidates, Φ
domains of one to a dozen values) variable elimination is the faster of the two below
about 10^5 joint assignments, belief propagation above. Either is for cross-checks and
side-by-side timing, never the engine: pgmpy has no log-space max-product, so
``can_run`` refuses large instances and long chains, and the plan notes when the
answer's rescaled probability is below the method's tolerance. pgmpy is imported only
when this backend runs (it takes about 2 s and warns at import).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.errors import BackendError
from factorgraph_nl.inference.registry import UNLIMITED, Budget, backend, report

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.plan import Plan

__all__ = ["METHODS", "TRUSTED_NATS", "PgmpyBP", "map_indices", "solve_network"]

#: Below exp(-TRUSTED_NATS) (about 1e-9) belief propagation's MAP answers are not to be trusted.
TRUSTED_NATS = 20.0
#: pgmpy's MAP routes this backend runs, and the rescaled cost (nats) each is trusted below.
METHODS = {"belief_propagation": TRUSTED_NATS, "variable_elimination": 700.0}


def _check_method(method: str) -> None:
    if method not in METHODS:
        raise BackendError(
            "unknown pgmpy MAP method", value=method, choices=list(METHODS), fix="pick one"
        )


@backend("pgmpy")
@dataclass
class PgmpyBP:
    """pgmpy MAP inference on small instances.

    Parameters
    ----------
    max_variables : int
        Longest graph it accepts (long chains drive probabilities below pgmpy's tolerance).
    max_joint : int
        Largest joint table (product of all domain sizes) it accepts.
    method : str
        pgmpy's MAP route, a key of :data:`METHODS`.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(4), variables=3, factors=3, infeasible=0.0)
    >>> PgmpyBP().plan(g).cost == g.best_plan_exhaustive().cost
    True
    >>> PgmpyBP(method="variable_elimination").plan(g).cost == g.best_plan_exhaustive().cost
    True
    """

    name: str = "pgmpy"
    max_variables: int = 12
    max_joint: int = 200_000
    method: str = "belief_propagation"

    def __post_init__(self) -> None:
        _check_method(self.method)

    def can_run(self, graph: GroundingGraph) -> bool | str:
        """True, or why pgmpy should not be trusted (or would be too slow) on ``graph``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> PgmpyBP(max_joint=100).can_run(example_graph())
        'pgmpy: 156 joint assignments is more than 100 (use fewer candidates; ...)'
        """
        joint = math.prod(v.size for v in graph.variables.values())
        if len(graph.variables) > self.max_variables:
            return (
                f"pgmpy: {len(graph.variables)} variables is longer than the "
                f"{self.max_variables} it can be trusted on (probabilities underflow its 1e-8 test)"
            )
        if joint > self.max_joint:
            return (
                f"pgmpy: {joint} joint assignments is more than {self.max_joint} "
                "(use fewer candidates; pgmpy is the reference on small instances only)"
            )
        for factor in graph.factors:
            if not np.isfinite(graph.log_table(factor)).any():
                return f"pgmpy: factor {factor.name} is impossible everywhere"
        return True

    def plan(self, graph: GroundingGraph, *, budget: Budget = UNLIMITED) -> Plan:
        """The MAP assignment by pgmpy (the budget is not divisible).

        Examples
        --------
        >>> from factorgraph_nl.testing import random_graph
        >>> PgmpyBP().plan(random_graph(np.random.default_rng(1), infeasible=0.0)).backend
        'pgmpy'
        """
        ok = self.can_run(graph)
        if ok is not True:
            raise BackendError("pgmpy cannot plan on this graph", value=ok, fix="use enumerate")
        from factorgraph_nl.graph.pgmpy_export import factor_offsets

        plan = graph.plan(map_indices(graph, self.method), backend=self.name)
        rescaled = plan.cost + math.fsum(factor_offsets(graph).values())
        note = self.method.replace("_", " ") + " (pgmpy)"
        if not rescaled < METHODS[self.method]:
            note += (
                f"; answer's rescaled probability exp(-{rescaled:.1f}) is below what "
                f"{self.method.replace('_', ' ')} resolves"
            )
        report(candidates=math.prod(v.size for v in graph.variables.values()), note=note)
        return plan


def map_indices(graph: GroundingGraph, method: str = "belief_propagation") -> dict[str, int]:
    """pgmpy's MAP assignment of ``graph``, as indices: what a user of pgmpy does with its tables.

    Export (integer states) with :func:`~factorgraph_nl.graph.pgmpy_export.to_pgmpy`, then
    :func:`solve_network`. No trust checks (see :meth:`PgmpyBP.can_run`); a variable no
    factor reads takes its first value.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> g.cost(map_indices(g)) == g.best_plan_exhaustive().cost
    True
    """
    from factorgraph_nl.graph.pgmpy_export import to_pgmpy

    _check_method(method)
    found = solve_network(to_pgmpy(graph, state_names=False), method)
    return {v: found.get(v, 0) for v in graph.variables}


def solve_network(model, method: str = "belief_propagation") -> dict[str, int]:
    """MAP states of a pgmpy network with integer states, component by component.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> from factorgraph_nl.graph.pgmpy_export import to_pgmpy
    >>> g = random_graph(np.random.default_rng(4), variables=3, factors=3, infeasible=0.0)
    >>> network = to_pgmpy(g, state_names=False)
    >>> solve_network(network) == solve_network(network, "variable_elimination")
    True
    """
    _check_method(method)
    found: dict[str, int] = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for part in _components(model):
            found.update(_map_query(part, method))
    return found


def _components(model):
    # pgmpy's junction tree needs a connected network: solve each component on its own.
    import networkx as nx
    from pgmpy.models import DiscreteMarkovNetwork

    parts = list(nx.connected_components(nx.Graph(model.edges()) if model.edges() else nx.Graph()))
    covered = set().union(*parts) if parts else set()
    parts += [{node} for node in model.nodes() if node not in covered]
    if len(parts) == 1:
        yield model
        return
    for nodes in parts:
        part = DiscreteMarkovNetwork()
        part.add_nodes_from(sorted(nodes))
        part.add_edges_from((a, b) for a, b in model.edges() if a in nodes)
        part.add_factors(*(f for f in model.get_factors() if set(f.scope()) <= nodes))
        yield part


def _state(factor, variable: str, value) -> int:
    # Integer states are their own index; a named network maps its names back to indices.
    if isinstance(value, (int, np.integer)):
        return int(value)
    return int(factor.state_names[variable].index(value))


def _map_query(model, method: str) -> dict[str, int]:
    from pgmpy.inference import BeliefPropagation, VariableElimination

    factors = model.get_factors()
    if len(model.nodes()) == 1:  # a junction tree of one clique: read the maximum off
        if not factors:
            return {}
        product = factors[0]
        for other in factors[1:]:
            product = product * other
        (variable,) = product.scope()
        return {variable: int(np.argmax(product.values))}
    solver = BeliefPropagation if method == "belief_propagation" else VariableElimination
    found = solver(model).map_query(variables=list(model.nodes()), show_progress=False)
    owner = {v: f for f in factors for v in f.scope()}
    return {v: _state(owner.get(v), v, value) for v, value in found.items()}
