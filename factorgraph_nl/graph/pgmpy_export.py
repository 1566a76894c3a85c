"""Export a grounding graph to pgmpy (the interchange and reference; docs/inference.md).

Each factor becomes one :class:`pgmpy.factors.discrete.DiscreteFactor` over the same
variables, with values ``exp(log_table - max(log_table))``: rescaled per factor so the
largest entry is 1 (pgmpy multiplies in linear space and loses precision on tiny values).
The product of all factors is therefore ``exp(-cost) * exp(sum of the factor maxima)``.
pgmpy is imported only here, when the export runs.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.errors import GraphError

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph

__all__ = ["factor_offsets", "to_pgmpy"]


def factor_offsets(graph: GroundingGraph) -> dict[str, float]:
    """The per-factor constant removed by the export: ``max`` of each log table.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(0), variables=2, factors=2, infeasible=0.0)
    >>> all(v <= 0 for v in factor_offsets(g).values())
    True
    """
    offsets = {}
    for factor in graph.factors:
        table = graph.log_table(factor)
        top = float(table.max()) if table.size else 0.0
        offsets[factor.name] = top if np.isfinite(top) else 0.0
    return offsets


def to_pgmpy(graph: GroundingGraph, *, state_names: bool = True) -> Any:
    """A pgmpy ``DiscreteMarkovNetwork``: one node per variable, one factor per factor.

    State names are the variables' labels (with ``state_names=False``, pgmpy's own
    integer states: the labels' indices, and about half the export time); two variables
    are joined by an edge when a factor touches both. A factor whose table is all
    ``-inf`` cannot be exported.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(0), variables=2, factors=2, infeasible=0.0)
    >>> network = g.to_pgmpy()
    >>> sorted(network.nodes()), len(network.get_factors())
    (['v0', 'v1'], 2)
    >>> g.to_pgmpy().get_factors()[0].state_names["v0"][:1], to_pgmpy(g, state_names=False
    ...     ).get_factors()[0].state_names["v0"][:1]
    (['v0=0'], [0])
    """
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from pgmpy.factors.discrete import DiscreteFactor
        from pgmpy.models import DiscreteMarkovNetwork

    network = DiscreteMarkovNetwork()
    network.add_nodes_from(graph.variables)
    offsets = factor_offsets(graph)
    factors = []
    for factor in graph.factors:
        table = graph.log_table(factor)
        if not np.isfinite(table).any():
            raise GraphError(
                f"factor {factor.name} is impossible everywhere",
                fix="check the world and the candidates: nothing is feasible",
            )
        values = np.exp(table - offsets[factor.name])
        names = list(factor.variables)
        for i, a in enumerate(names):
            for b in names[i + 1 :]:
                network.add_edge(a, b)
        named = {v: list(graph.variables[v].labels) for v in names} if state_names else {}
        factors.append(
            DiscreteFactor(names, [graph.variables[v].size for v in names], values, named)
        )
    network.add_factors(*factors)
    return network
