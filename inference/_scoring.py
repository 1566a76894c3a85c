"""Vectorised scoring shared by the backends: the cost of every joint state, Φ minimised.

Φ of one SDC (its figure, landmark and segment variables) touches only that SDC's
factors, so for every joint state (robot path, person paths) the best Φ is found SDC by
SDC with one ``argmin`` over a broadcast cost array: Alg. 1's inner minimisation over
objects and pathlets, done for all candidates at once. Correspondence variables joined
by a factor form one group; factors on state variables only are added afterwards.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.errors import BackendError

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph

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
    (['robot_path', 'person_path[person]'], (13, 3))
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
        (13,)
        """
        axis = self.states.index("robot_path")
        other = tuple(i for i in range(self.total.ndim) if i != axis)
        return self.total.min(axis=other) if other else self.total


@dataclass(frozen=True)
class _Term:
    """One factor's table, transposed (``order``) and placed on ``positions`` of the axes."""

    factor: Any
    order: tuple[int, ...] | None  # None: the table's axes are already in order
    positions: tuple[int, ...]


@dataclass(frozen=True)
class _Group:
    corr: tuple[str, ...]
    touched: tuple[str, ...]  # the state variables the group's factors read
    terms: tuple[_Term, ...]


@dataclass(frozen=True)
class _Program:
    """What :func:`state_costs` does on a graph structure, worked out once (sizes vary)."""

    states: tuple[str, ...]
    groups: tuple[_Group, ...]
    rest: tuple[_Term, ...]


def _term(factor, axes: tuple[str, ...]) -> _Term:
    order = tuple(
        sorted(range(len(factor.variables)), key=lambda i: axes.index(factor.variables[i]))
    )
    positions = tuple(axes.index(factor.variables[i]) for i in order)
    return _Term(factor, None if order == tuple(range(len(order))) else order, positions)


def _compile(graph: GroundingGraph) -> _Program:
    states = tuple(v for v, var in graph.variables.items() if var.kind == "state")
    groups, grouped = [], set()
    for corr, factors in correspondence_groups(graph):
        touched = tuple(v for v in states if any(v in f.variables for f in factors))
        axes = tuple(corr) + touched  # the tables' own order: Φ axes first, no transposes
        groups.append(_Group(tuple(corr), touched, tuple(_term(f, axes) for f in factors)))
        grouped.update(f.name for f in factors)
    rest = tuple(_term(f, states) for f in graph.factors if f.name not in grouped)
    return _Program(states, tuple(groups), rest)


# id(factors tuple) -> (that tuple, variable names and kinds, program). Graphs re-made with
# new evidence or candidates share their factors tuple, so a re-plan finds its program here;
# holding the tuple keeps its id from being reused while the entry lives.
_PROGRAMS: dict[int, tuple[tuple, tuple, _Program]] = {}
_MAX_PROGRAMS = 64


def _program(graph: GroundingGraph) -> _Program:
    factors = graph.factors
    signature = tuple((name, var.kind) for name, var in graph.variables.items())
    known = _PROGRAMS.get(id(factors))
    if known is not None and known[0] is factors and known[1] == signature:
        return known[2]
    program = _compile(graph)
    if len(_PROGRAMS) >= _MAX_PROGRAMS:
        del _PROGRAMS[next(iter(_PROGRAMS))]
    _PROGRAMS[id(factors)] = (factors, signature, program)
    return program


def _placed(graph: GroundingGraph, term: _Term, ndim: int) -> np.ndarray:
    table = graph.log_table(term.factor)
    if term.order is not None:
        table = table.transpose(term.order)
    shape = [1] * ndim
    for position, size in zip(term.positions, table.shape, strict=True):
        shape[position] = size
    return table.reshape(shape)


def state_costs(graph: GroundingGraph, max_entries: int = 5 * 10**7) -> StateCosts:
    """Score every joint state of ``graph`` (numpy over the factor tables).

    Each correspondence group is minimised over the state axes its own factors read
    only (a relation reads the robot's path, not the people's), then broadcast into the
    total; a group whose Φ has one assignment needs no ``argmin``. Every entry of
    ``total`` is the same sum of factor costs, in the same order, as over the whole
    joint state space. The bookkeeping (groups, axis orders) is worked out once per
    graph structure and reused by graphs that share its factors (every re-plan).

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(5), variables=4, factors=5)
    >>> g.cost(state_costs(g).argmin()) == g.best_plan_exhaustive().cost
    True
    """
    program = _program(graph)
    variables = graph.variables
    states = list(program.states)
    shape = tuple(variables[v].size for v in states)
    total = np.zeros(shape)
    choices = []
    for group in program.groups:
        sub_shape = tuple(variables[v].size for v in group.touched)
        corr_shape = tuple(variables[v].size for v in group.corr)
        entries = math.prod(sub_shape) * math.prod(corr_shape)
        if entries > max_entries:
            raise BackendError(
                "too many joint assignments to enumerate",
                value=int(entries),
                fix="use fewer candidate paths (CandidateConfig.max_paths) or another backend",
            )
        ndim = len(sub_shape) + len(corr_shape)
        log = None  # the sum of the group's log tables; cost = -log (negation is exact)
        for term in group.terms:
            placed = _placed(graph, term, ndim)
            log = placed if log is None else log + placed
        if log is None:  # a Φ variable no factor reads: every value costs nothing
            log = np.zeros(corr_shape + sub_shape)
        elif log.shape != corr_shape + sub_shape:
            log = np.broadcast_to(log, corr_shape + sub_shape)
        flat = log.reshape((-1, *sub_shape))
        if len(flat) == 1:  # Φ is decided: nothing to minimise
            best = np.zeros(sub_shape, dtype=np.intp)
            value = flat[0]
        else:  # the first maximum in C order over Φ = the first minimum cost
            best = np.asarray(flat.argmax(axis=0))
            value = flat.max(axis=0)
        expand = [variables[v].size if v in group.touched else 1 for v in states]
        total = total - value.reshape(expand)
        best = best.reshape(expand)
        if best.shape != shape:  # indexed by the whole joint state
            best = np.broadcast_to(best, shape)
        choices.append((list(group.corr), best, corr_shape))
    for term in program.rest:
        total = total - _placed(graph, term, len(states))
    return StateCosts(states, total, choices)
