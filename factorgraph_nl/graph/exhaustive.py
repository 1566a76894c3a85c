"""The exact optimum of a small grounding graph by brute force: the reference every backend meets.

Every factor's table is broadcast over the joint space of all variables and summed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.errors import GraphError

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.plan import Plan

__all__ = ["cost_on_axes", "exhaustive_argmin", "joint_cost_table"]


def cost_on_axes(graph: GroundingGraph, factor, axes: list[str]) -> np.ndarray:
    """Minus the factor's table, transposed and expanded onto ``axes``.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(0), variables=2, factors=1, max_size=3)
    >>> f = g.factors[0]
    >>> cost_on_axes(g, f, list(g.variables)).ndim
    2
    """
    table = graph.log_table(factor)
    order = sorted(range(len(factor.variables)), key=lambda i: axes.index(factor.variables[i]))
    moved = np.transpose(table, order)
    expand = [1] * len(axes)
    for i in order:
        expand[axes.index(factor.variables[i])] = table.shape[i]
    return 0.0 - moved.reshape(expand)


def joint_cost_table(graph: GroundingGraph, max_entries: int = 10**7) -> np.ndarray:
    """The cost of every joint assignment: one axis per variable, in ``graph.variables`` order.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(0), variables=2, factors=3, max_size=3)
    >>> table = joint_cost_table(g)
    >>> table.shape == tuple(v.size for v in g.variables.values())
    True
    """
    names = list(graph.variables)
    shape = tuple(graph.variables[n].size for n in names)
    entries = int(np.prod(shape, dtype=float))
    if entries > max_entries:
        raise GraphError(
            "joint table too large for exhaustive search",
            value=entries,
            fix=f"use a graph with at most {max_entries} joint assignments, or another backend",
        )
    total = np.zeros(shape)
    for factor in graph.factors:
        total = total + cost_on_axes(graph, factor, names)
    return total


def exhaustive_argmin(graph: GroundingGraph, max_entries: int = 10**7) -> Plan:
    """The exact minimum-cost plan (first in C order among ties).

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(3), variables=3, factors=4)
    >>> best = exhaustive_argmin(g)
    >>> import itertools
    >>> sizes = [range(v.size) for v in g.variables.values()]
    >>> brute = min(g.cost(dict(zip(g.variables, a))) for a in itertools.product(*sizes))
    >>> best.cost == brute
    True
    """
    table = joint_cost_table(graph, max_entries)
    flat = int(np.argmin(table))
    index = np.unravel_index(flat, table.shape)
    assignment = {name: int(i) for name, i in zip(graph.variables, index, strict=True)}
    return graph.plan(assignment, backend="exhaustive")
