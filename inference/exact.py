"""The exact optimum with each SDC's correspondence variables eliminated first (``exact``).

Φ of one SDC touches only that SDC's factors, so for every joint state the best Φ is
found SDC by SDC (Alg. 1's inner minimisation), and only the state variables are searched
jointly. Same optimum as :func:`~factorgraph_nl.graph.exhaustive.exhaustive_argmin`, on far
larger graphs.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.errors import GraphError
from factorgraph_nl.graph.exhaustive import cost_on_axes
from factorgraph_nl.inference._scoring import correspondence_groups

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.plan import Plan

__all__ = ["exact_argmin"]


def exact_argmin(graph: GroundingGraph, max_entries: int = 10**7) -> Plan:
    """The exact optimum, eliminating each group of correspondence variables first.

    Φ of one SDC touches only that SDC's factors, so for every joint state the best Φ is
    found SDC by SDC (Alg. 1's inner minimisation), and only the state variables are
    searched jointly. Same optimum as :func:`exhaustive_argmin`, on far larger graphs.

    Examples
    --------
    >>> from factorgraph_nl.graph.exhaustive import exhaustive_argmin
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(5), variables=4, factors=5)
    >>> exact_argmin(g).cost == exhaustive_argmin(g).cost
    True
    """
    states = [v for v, var in graph.variables.items() if var.kind == "state"]
    shape = tuple(graph.variables[v].size for v in states)
    if int(np.prod(shape, dtype=float)) > max_entries:
        raise GraphError(
            "joint state table too large for exact search",
            value=int(np.prod(shape, dtype=float)),
            fix=f"use at most {max_entries} joint candidate paths, or another backend",
        )
    total = np.zeros(shape)
    in_groups = set()
    choices = []
    for corr, factors in correspondence_groups(graph):
        axes = states + corr
        cost = np.zeros(shape + tuple(graph.variables[v].size for v in corr))
        for factor in factors:
            cost = cost + cost_on_axes(graph, factor, axes)
            in_groups.add(factor.name)
        flat = cost.reshape((*shape, -1))
        best = flat.argmin(axis=-1)
        total = total + np.take_along_axis(flat, best[..., None], axis=-1)[..., 0]
        choices.append((corr, best, cost.shape[len(states) :]))
    for factor in graph.factors:
        if factor.name not in in_groups:
            total = total + cost_on_axes(graph, factor, states)
    state_index = np.unravel_index(int(np.argmin(total)), shape) if states else ()
    assignment = {v: int(i) for v, i in zip(states, state_index, strict=True)}
    for corr, best, corr_shape in choices:
        picked = np.unravel_index(int(best[tuple(state_index)]), corr_shape)
        assignment.update({v: int(i) for v, i in zip(corr, picked, strict=True)})
    return graph.plan(assignment, backend="exact")
