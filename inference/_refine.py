"""Exact scoring of robot paths from several sources, and local refinement around the best.

:class:`PathPool` scores robot paths with every factor of a graph, exactly as enumeration
scores candidates (every person path, Φ minimised per SDC), and keeps the best one. It
takes the graph's own candidates (breadth-first, built and goal-directed ones) and paths
grown from the roadmap (:class:`~factorgraph_nl.candidates.breadth_first.PathPrefix`), so
a search that feeds it the graph's candidates never returns a plan enumeration would beat.

:meth:`PathPool.refine` then walks the pathlet tree around the best paths found: each
round takes those of the ``width`` cheapest paths so far that it has not expanded yet and
scores every one-pathlet extension of each, the path one pathlet shorter and its other
one-pathlet extensions (the siblings); it stops when the ``width`` cheapest have all been
expanded, after ``rounds`` rounds, or when the budget ends.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.inference import _pathlets
from factorgraph_nl.inference._scoring import state_costs

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.inference.registry import BudgetClock
    from factorgraph_nl.world.paths import PathSet

__all__ = ["PathPool", "pieces_of"]


def pieces_of(label: str) -> tuple[tuple[int, bool], ...] | None:
    """The pathlet pieces a candidate label names ("+12,-40"), or None (stay, goal, trail).

    Examples
    --------
    >>> pieces_of("+12,-40"), pieces_of("stay"), pieces_of("-3,+4@person")
    (((12, True), (40, False)), None, None)
    """
    parts = label.split(",")
    if not all(len(p) > 1 and p[0] in "+-" and p[1:].isdigit() for p in parts):
        return None
    return tuple((int(p[1:]), p[0] == "+") for p in parts)


class PathPool:
    """The robot paths scored so far on ``graph`` and the cheapest of them.

    Parameters
    ----------
    graph : GroundingGraph
        The graph whose factors score every path.
    clock : BudgetClock
        Charged with every candidate pair scored.
    pairs : int
        Person-path combinations per robot path (for the budget).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> from factorgraph_nl.inference.registry import Budget
    >>> g = example_graph()
    >>> pool = PathPool(g, Budget().start(), pairs=3)
    >>> pool.score_set(g.paths("robot_path"))
    True
    >>> bool(abs(pool.best_cost - g.best_plan_exhaustive().cost) < 1e-9)
    True
    """

    def __init__(self, graph: GroundingGraph, clock: BudgetClock, pairs: int) -> None:
        self.graph = graph
        self.clock = clock
        self.pairs = pairs
        self.best_cost = math.inf
        self.best_row: PathSet | None = None
        self.cost_of: dict[tuple, float] = {}  # pieces -> cost, for the grown paths
        self.prefix_of: dict[tuple, Any] = {}
        self.scored = 0
        self.cache: dict = {}  # the chain's grounding costs, shared by its runs
        self.expanded: set[tuple] = set()  # paths whose neighbours have been scored
        self.table: Any = None  # the chain's continuations (built on first use)
        self.routes: dict[tuple, Any] = {}  # the roadmap's routes to goals, asked once each

    def _route(self, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
        # Every set of paths asks for the same few routes (robot position to each goal).
        key = (*np.asarray(start, float).round(9), *np.asarray(goal, float).round(9))
        if key not in self.routes:
            try:
                self.routes[key] = self.graph.world.roadmap.route(start, goal)
            except FgnlError as error:
                self.routes[key] = error
        found = self.routes[key]
        if isinstance(found, FgnlError):
            raise found
        return found

    def score_set(self, candidates: PathSet, view: GroundingGraph | None = None) -> bool:
        """Score every candidate of ``candidates``; True if one beats the best so far.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> from factorgraph_nl.inference.registry import Budget
        >>> g = example_graph()
        >>> PathPool(g, Budget().start(), pairs=3).score_set(g.paths("robot_path"))
        True
        """
        if view is None:
            view = _pathlets.with_robot_paths(self.graph, candidates)
        per_path = state_costs(view).per_robot_path()
        self.clock.charge(len(candidates) * self.pairs)
        self.scored += len(candidates)
        for label, cost in zip(candidates.labels, per_path, strict=True):
            pieces = pieces_of(label)
            if pieces is not None:
                self.cost_of[pieces] = min(float(cost), self.cost_of.get(pieces, math.inf))
        i = int(np.argmin(per_path))
        if per_path[i] < self.best_cost:
            self.best_cost, self.best_row = float(per_path[i]), candidates.select([i])
            return True
        return False

    def score_prefixes(self, prefixes: list[Any]) -> bool:
        """Score grown paths (and their goal-directed variants) not scored before.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> from factorgraph_nl.inference.registry import Budget
        >>> g = example_graph()
        >>> PathPool(g, Budget().start(), pairs=3).score_prefixes(_pathlets.roots(g))
        True
        """
        fresh, seen = [], set()
        for p in prefixes:
            if p.pieces and p.pieces not in self.cost_of and p.pieces not in seen:
                seen.add(p.pieces)
                self.prefix_of.setdefault(p.pieces, p)
                fresh.append(p)
        if not fresh:
            return False
        # Goal-directed variants per number of pathlets (as a beam gets them per level):
        # a set gets those of its paths nearest each goal only.
        fresh.sort(key=lambda p: len(p.pieces))
        sizes = [len(p.pieces) for p in fresh]
        groups = [sizes.count(n) for n in sorted(set(sizes))]
        candidates = _pathlets.to_path_set(
            self.graph, fresh, sizes[-1], with_goals=True, groups=groups, route=self._route
        )
        return self.score_set(candidates)

    def score_own_variants(self, paths: list[tuple]) -> bool:
        """Score the goal-directed variants of each of ``paths`` (pieces) on its own.

        A set of paths gets one variant per goal, from its path nearest the goal; the
        cheapest paths also get their own. True when one beats the best so far.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> from factorgraph_nl.inference.registry import Budget
        >>> g = example_graph()
        >>> pool = PathPool(g, Budget().start(), pairs=3)
        >>> pool.score_own_variants([_pathlets.roots(g)[0].pieces]) in (True, False)
        True
        """
        found = [p for p in (self.prefix(k) for k in paths) if p is not None]
        if not found or not self.graph.goals:
            return False
        candidates = _pathlets.to_path_set(
            self.graph,
            found,
            max(len(p.pieces) for p in found),
            with_goals=True,
            groups=[1] * len(found),
            route=self._route,
        )
        return self.score_set(candidates)

    def prefix(self, pieces: tuple) -> Any | None:
        """The grown path with exactly ``pieces``, rebuilt from the roots (None if none).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> from factorgraph_nl.inference.registry import Budget
        >>> g = example_graph()
        >>> pool = PathPool(g, Budget().start(), pairs=3)
        >>> root = _pathlets.roots(g)[0]
        >>> pool.prefix(root.pieces).pieces == root.pieces
        True
        """
        if pieces in self.prefix_of:
            return self.prefix_of[pieces]
        found = None
        for root in _pathlets.roots(self.graph):
            if root.pieces == pieces[: len(root.pieces)]:
                found = root
                break
        if found is None:
            return None
        while len(found.pieces) < len(pieces):
            step = pieces[len(found.pieces)]
            children = _pathlets.extend(self.graph, found)
            found = next((c for c in children if c.pieces[-1] == step), None)
            if found is None:
                return None
        self.prefix_of[pieces] = found
        return found

    def neighbours(self, pieces: tuple) -> list[Any]:
        """One pathlet more, one pathlet less and the siblings of the path ``pieces``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> from factorgraph_nl.inference.registry import Budget
        >>> g = example_graph()
        >>> pool = PathPool(g, Budget().start(), pairs=3)
        >>> len(pool.neighbours(_pathlets.roots(g)[0].pieces)) >= 1
        True
        """
        here = self.prefix(pieces)
        if here is None:
            return []
        out = []
        if _pathlets.path_length(here) < _pathlets.reach(self.graph):
            out += _pathlets.extend(self.graph, here)
        if len(pieces) > 1:
            parent = self.prefix(pieces[:-1])
            if parent is not None:
                out.append(parent)
                out += _pathlets.extend(self.graph, parent)
        return [p for p in out if p.pieces != pieces]

    def refine(self, width: int, rounds: int, per_length: int = 0) -> int:
        """Local search around the ``width`` cheapest grown paths, and the ``per_length``
        cheapest of each number of pathlets; the rounds that ran.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> from factorgraph_nl.inference.registry import Budget
        >>> g = example_graph()
        >>> pool = PathPool(g, Budget().start(), pairs=3)
        >>> _ = pool.score_prefixes(_pathlets.roots(g))
        >>> pool.refine(width=4, rounds=3) >= 1
        True
        """
        expanded = self.expanded
        done = 0
        for _ in range(rounds):
            if self.clock.exhausted():
                break
            ranked = self.ranked(len(self.cost_of))
            # The cheapest overall, and the cheapest of each number of pathlets (a short
            # path that the verbs favour grows even when longer ones are cheaper now).
            shortest: dict[int, int] = {}
            starts = []
            for k in ranked:
                if len(starts) < width or shortest.get(len(k), 0) < per_length:
                    shortest[len(k)] = shortest.get(len(k), 0) + 1
                    if k not in expanded:
                        starts.append(k)
            if not starts:  # the `width` cheapest paths have all been expanded
                break
            expanded.update(starts)
            self.score_prefixes([p for k in starts for p in self.neighbours(k)])
            self.score_own_variants(starts)
            done += 1
        return done

    def ranked(self, width: int) -> list[tuple]:
        """The pieces of the ``width`` cheapest grown paths scored so far.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> from factorgraph_nl.inference.registry import Budget
        >>> g = example_graph()
        >>> pool = PathPool(g, Budget().start(), pairs=3)
        >>> _ = pool.score_prefixes(_pathlets.roots(g))
        >>> len(pool.ranked(1))
        1
        """
        return sorted(self.cost_of, key=lambda k: (self.cost_of[k], len(k), k))[:width]

    def complete(self, sdcs: list[int], *, width: int, cuts: int = 8) -> bool:
        """Continue the ``width`` cheapest paths, cut after up to ``cuts`` of their pathlets
        (spread along them, the last included), by the chain's cheapest continuations for
        ``sdcs`` (one per pathlet that may follow the cut,
        :mod:`~factorgraph_nl.inference._completion`), and score them all.

        True when one of them beats the best path so far.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> from factorgraph_nl.inference.registry import Budget
        >>> g = example_graph()
        >>> pool = PathPool(g, Budget().start(), pairs=3)
        >>> _ = pool.score_prefixes(_pathlets.roots(g))
        >>> pool.complete([1], width=2) in (True, False)
        True
        """
        from factorgraph_nl.inference._completion import completion_table

        if self.table is None:
            self.table = completion_table(self.graph, sdcs, cache=self.cache)
        found, seen = [], set()
        for pieces in self.ranked(width):
            # At most `cuts` cut points a path, spread along it (long horizons: long paths).
            points = np.unique(np.linspace(1, len(pieces), min(len(pieces), cuts)).round())
            for cut in points.astype(int):
                head = pieces[:cut]
                prefix = self.prefix(head) if head not in seen else None
                seen.add(head)
                if prefix is not None:
                    found += self.table.continuations(self.graph, prefix)
        return self.score_prefixes(found)
