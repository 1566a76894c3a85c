"""The reference backend: pgmpy's max-calibrated belief propagation (DESIGN.md §3).

The graph is exported with :meth:`~factorgraph_nl.graph.GroundingGraph.to_pgmpy` (a
``DiscreteMarkovNetwork``, each factor rescaled so its largest entry is 1) and solved
with ``BeliefPropagation(model).map_query(...)``, which calibrates a junction tree with
max-product in linear space. It is for cross-checks and side-by-side timing, never the
engine: pgmpy has no log-space max-product, its calibration test uses ``atol=1e-8``, and
it silently returns wrong MAP answers once the best assignment's probability falls
below about 1e-9. So ``can_run`` refuses large instances and long chains, and the plan
notes when the answer's rescaled probability is below that tolerance. pgmpy is imported
only when this backend runs (it takes about 2 s and warns at import).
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
    from factorgraph_nl.graph import GroundingGraph
    from factorgraph_nl.plan import Plan

__all__ = ["TRUSTED_NATS", "PgmpyBP"]

#: Below exp(-TRUSTED_NATS) (about 1e-9) pgmpy's MAP answers are not to be trusted.
TRUSTED_NATS = 20.0


@backend("pgmpy")
@dataclass
class PgmpyBP:
    """pgmpy belief propagation on small instances.

    Parameters
    ----------
    max_variables : int
        Longest graph it accepts (long chains drive probabilities below pgmpy's tolerance).
    max_joint : int
        Largest joint table (product of all domain sizes) it accepts.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(4), variables=3, factors=3, infeasible=0.0)
    >>> PgmpyBP().plan(g).cost == g.best_plan_exhaustive().cost
    True
    """

    name: str = "pgmpy"
    max_variables: int = 12
    max_joint: int = 200_000

    def can_run(self, graph: GroundingGraph) -> bool | str:
        """True, or why pgmpy should not be trusted (or would be too slow) on ``graph``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> PgmpyBP(max_joint=100).can_run(example_graph())
        'pgmpy: 144 joint assignments is more than 100 (use fewer candidates; ...)'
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
        """The MAP assignment by pgmpy belief propagation (the budget is not divisible).

        Examples
        --------
        >>> from factorgraph_nl.testing import random_graph
        >>> PgmpyBP().plan(random_graph(np.random.default_rng(1), infeasible=0.0)).backend
        'pgmpy'
        """
        ok = self.can_run(graph)
        if ok is not True:
            raise BackendError("pgmpy cannot plan on this graph", value=ok, fix="use enumerate")
        from factorgraph_nl.pgmpy_export import factor_offsets

        model = graph.to_pgmpy()
        found: dict[str, str] = {}
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for part in _components(model):
                found.update(_map_query(part))
        assignment = {
            v: graph.variables[v].labels[0] if found.get(v) is None else str(found[v])
            for v in graph.variables
        }
        plan = graph.plan(assignment, backend=self.name)
        rescaled = plan.cost + math.fsum(factor_offsets(graph).values())
        note = "junction-tree max-product"
        if not rescaled < TRUSTED_NATS:
            note += f"; answer's rescaled probability exp(-{rescaled:.1f}) is below 1e-9"
        report(candidates=math.prod(v.size for v in graph.variables.values()), note=note)
        return plan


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


def _map_query(model) -> dict[str, str]:
    from pgmpy.inference import BeliefPropagation

    if len(model.nodes()) == 1:  # a junction tree of one clique: read the maximum off
        if not model.get_factors():
            (variable,) = model.nodes()
            return {variable: None}
        product = model.get_factors()[0]
        for other in model.get_factors()[1:]:
            product = product * other
        (variable,) = product.scope()
        best = int(np.argmax(product.values))
        return {variable: str(product.state_names[variable][best])}
    return dict(
        BeliefPropagation(model).map_query(variables=list(model.nodes()), show_progress=False)
    )
