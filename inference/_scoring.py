"""Vectorised scoring shared by the backends: the cost of every joint state, Φ minimised.

Φ of one SDC (its figure, landmark and segment variables) touches only that SDC's
factors, so for every joint state (robot path, person paths) the best Φ is found SDC by
SDC with one ``argmin`` over a broadcast cost array: Alg. 1's inner minimisation over
objects and pathlets, done for all candidates at once. Correspondence variables joined
by a factor form one group; factors on state variables only are added afterwards.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.errors import BackendError

if TYPE_CHECKING:
    from factorgraph_nl.graph import GroundingGraph

__all__ = ["StateCosts", "correspondence_groups", "cost_on_axes", "state_costs"]


def cost_on_axes(graph: GroundingGraph, factor, axes: list[str]) -> np.ndarray:
    """Minus the factor's log table, transposed and expanded to broadcast over ``axes``.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(0), variables=2, factors=2)
    >>> cost_on_axes(g, g.factors[0], ["v0", "v1"]).ndim
    2
    """
    table = graph.log_table(factor)
    order = sorted(range(len(factor.variables)), key=lambda i: axes.index(factor.variables[i]))
    moved = np.transpose(table, order)
    expand = [1] * len(axes)
    for i in order:
        expand[axes.index(factor.variables[i])] = table.shape[i]
    return 0.0 - moved.reshape(expand)


def correspondence_groups(graph: GroundingGraph) -> list[tuple[list[str], list]]:
    """Groups of correspondence variables joined by factors, each with its factors.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> [sorted(v) for v, _ in correspondence_groups(example_graph())][1]
    ['figure[1]', 'landmark[1]', 'segment[1]']
    """
    parent = {v: v for v, var in graph.variables.items() if var.kind == "correspondence"}

    def root(v: str) -> str:
        while parent[v] != v:
            v = parent[v]
        return v

    for factor in graph.factors:
        corr = [v for v in factor.variables if v in parent]
        for v in corr[1:]:
            parent[root(v)] = root(corr[0])
    groups: dict[str, tuple[list[str], list]] = {}
    for v in parent:
        groups.setdefault(root(v), ([], []))[0].append(v)
    for factor in graph.factors:
        corr = [v for v in factor.variables if v in parent]
        if corr:
            groups[root(corr[0])][1].append(factor)
    return list(groups.values())


@dataclass(frozen=True, eq=False)
class StateCosts:
    """The cost of every joint state with Φ minimised, and how to recover that Φ.

    ``total`` has one axis per state variable (``states`` order); ``choices`` holds, per
    correspondence group, its variables, the flat argmin per joint state and its shape.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> sc = state_costs(example_graph())
    >>> sc.states, sc.total.shape
    (['robot_path', 'person_path[person]'], (12, 3))
    """

    states: list[str]
    total: np.ndarray
    choices: list[tuple[list[str], np.ndarray, tuple[int, ...]]]

    def argmin(self) -> dict[str, int]:
        """The best full assignment (indices; first in C order among ties).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> round(g.cost(state_costs(g).argmin()), 6) == round(g.best_plan_exhaustive().cost, 6)
        True
        """
        flat = int(np.argmin(self.total)) if self.total.size else 0
        index = np.unravel_index(flat, self.total.shape) if self.states else ()
        return self.assignment_at(tuple(int(i) for i in index))

    def assignment_at(self, state_index: tuple[int, ...]) -> dict[str, int]:
        """The full assignment of one joint state with its best Φ.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> sorted(state_costs(example_graph()).assignment_at((0, 0)))[:2]
        ['figure[0]', 'figure[1]']
        """
        assignment = {v: int(i) for v, i in zip(self.states, state_index, strict=True)}
        for corr, best, corr_shape in self.choices:
            picked = np.unravel_index(int(best[tuple(state_index)]), corr_shape)
            assignment.update({v: int(i) for v, i in zip(corr, picked, strict=True)})
        return assignment

    def per_robot_path(self) -> np.ndarray:
        """The best cost of each robot candidate over every person path: (N,).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> state_costs(example_graph()).per_robot_path().shape
        (12,)
        """
        axis = self.states.index("robot_path")
        other = tuple(i for i in range(self.total.ndim) if i != axis)
        return self.total.min(axis=other) if other else self.total


def state_costs(graph: GroundingGraph, max_entries: int = 5 * 10**7) -> StateCosts:
    """Score every joint state of ``graph`` (numpy over the factor tables).

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(5), variables=4, factors=5)
    >>> g.cost(state_costs(g).argmin()) == g.best_plan_exhaustive().cost
    True
    """
    states = [v for v, var in graph.variables.items() if var.kind == "state"]
    shape = tuple(graph.variables[v].size for v in states)
    total = np.zeros(shape)
    in_groups: set[str] = set()
    choices = []
    for corr, factors in correspondence_groups(graph):
        corr_shape = tuple(graph.variables[v].size for v in corr)
        entries = float(np.prod(shape, dtype=float)) * float(np.prod(corr_shape, dtype=float))
        if entries > max_entries:
            raise BackendError(
                "too many joint assignments to enumerate",
                value=int(entries),
                fix="use fewer candidate paths (CandidateConfig.max_paths) or another backend",
            )
        axes = states + corr
        cost = np.zeros(shape + corr_shape)
        for factor in factors:
            cost = cost + cost_on_axes(graph, factor, axes)
            in_groups.add(factor.name)
        flat = cost.reshape((*shape, -1))
        best = flat.argmin(axis=-1)
        total = total + np.take_along_axis(flat, best[..., None], axis=-1)[..., 0]
        choices.append((corr, best, corr_shape))
    for factor in graph.factors:
        if factor.name not in in_groups:
            total = total + cost_on_axes(graph, factor, states)
    return StateCosts(states, total, choices)
