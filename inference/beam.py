"""Beam search: the same cost as enumeration, searched far deeper for the same budget.

On a graph built from a command, the beam grows the robot's paths pathlet by pathlet
from the current position (its own candidates, beyond the graph's breadth-first ones):
each level extends every path in the beam by every next pathlet, scores all of them
exactly as :class:`~factorgraph_nl.inference.enumerate.Enumerate` does (every person
path, Φ minimised per SDC, the robot stopping where the path ends) and keeps the
``width`` best. Paths that already reach the horizon are not extended. The graph's
built candidates (:func:`~factorgraph_nl.inference._pathlets.constructed`: a follow
clause's trail, a yield's wait), which no pathlet sequence reproduces, are scored once
with the first level, so the beam never lacks a plan enumeration would find. ``width`` and
``depth`` are parameters; ``width x branching x depth`` paths are scored, where
breadth-first enumeration of the same number stops a few pathlets out. Under a
candidate budget the beam narrows so that all ``depth`` levels fit in it. The plan it
returns is over ``graph.with_candidates(robot=...)``: the same factors and evidence,
the robot path being the one the beam found.

On any other graph (hand-made tables) it is a beam over variables: assign one variable
at a time, rank partial assignments by the cost of the factors they fix plus, for every
other factor, its minimum over the unassigned variables (a lower bound), and keep the
``width`` best. With a beam as wide as the largest level this is exact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.inference import _pathlets
from factorgraph_nl.inference._scoring import state_costs
from factorgraph_nl.inference.enumerate import has_paths, person_pairs
from factorgraph_nl.inference.registry import UNLIMITED, Budget, BudgetClock, backend, report

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.plan import Plan

__all__ = ["BeamSearch", "variable_beam"]


@backend("beam")
@dataclass
class BeamSearch:
    """Beam search over pathlet extensions (built graphs) or over variables (others).

    Parameters
    ----------
    width : int
        Paths (or partial assignments) kept per level.
    depth : int
        Pathlets the robot's paths may extend beyond the one they start on.
    extend : bool
        False: search the graph's own candidates only (a beam over its variables).
    variable_width : int
        Partial assignments kept per level by the beam over variables (cheap: no paths
        are scored), wide enough that small graphs are searched exactly.
    batch_levels : bool
        Score a level the beam keeps whole (no more than ``width`` paths) later, together
        with the next level that has to be cut: the same paths and costs, fewer fixed
        costs per re-plan. False scores every level as it comes. Without effect under a
        candidate budget, which counts each level as it goes.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph, random_graph
    >>> g = random_graph(np.random.default_rng(2), variables=4, factors=4)
    >>> BeamSearch(variable_width=81).plan(g).cost == g.best_plan_exhaustive().cost
    True
    >>> deep = BeamSearch(width=8, depth=6).plan(example_graph())
    >>> deep.cost <= example_graph().best_plan_exhaustive().cost + 1e-9
    True
    """

    name: str = "beam"
    width: int = 32
    depth: int = 16
    extend: bool = True
    variable_width: int = 4096
    batch_levels: bool = True

    def plan(self, graph: GroundingGraph, *, budget: Budget = UNLIMITED) -> Plan:
        """The best plan the beam finds within ``budget``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> BeamSearch(width=4, depth=3).plan(example_graph()).backend
        'beam'
        """
        clock = budget.start()
        if self.extend and has_paths(graph):
            return self._pathlet_beam(graph, clock)
        assignment = variable_beam(graph, self.variable_width, clock)
        report(
            candidates=clock.candidates, note=f"beam over variables, width {self.variable_width}"
        )
        return graph.plan(assignment, backend=self.name)

    # ----------------------------------------------------------------- built graphs
    def _pathlet_beam(self, graph: GroundingGraph, clock: BudgetClock) -> Plan:
        slots = self.depth + 1
        horizon = _pathlets.reach(graph)
        pairs = person_pairs(graph)
        width = self.width
        if clock.budget.max_candidates is not None:
            # Narrow enough that `depth` levels of about 3 children a path fit the budget.
            width = min(width, max(2, clock.budget.max_candidates // (3 * pairs * self.depth)))
        frontier = _pathlets.roots(graph)
        scored_paths = [p for p in frontier if p.pieces]
        frontier = [p for p in frontier if not p.pieces] + scored_paths
        seen = {p.pieces for p in scored_paths}
        best = (math.inf, None, None)  # cost, path, assignment labels
        level_paths = scored_paths
        levels = 0
        # A level kept whole need not be ranked yet (see batch_levels).
        batch = self.batch_levels and clock.budget.max_candidates is None
        pending: list[list] = []
        # The graph's built candidates (a trail, a yield's wait) compete once, with the
        # first levels scored: growing pathlets never produces their timing.
        extras = _pathlets.constructed(graph, slots)
        while True:
            pending.append(level_paths)
            final = levels >= self.depth or clock.exhausted()
            if final or not batch or len(level_paths) > width:
                best, order = self._score(graph, pending, slots, best, clock, pairs, extras)
                pending, extras = [], None
                if clock.exhausted() or levels >= self.depth:
                    break
                keep = [level_paths[i] for i in order[:width]]
            else:
                keep = list(level_paths)
            # Pieceless roots (the robot is at a node) still have to grow.
            keep += [p for p in frontier if not p.pieces and levels == 0]
            growing = [p for p in keep if _pathlets.path_length(p) < horizon]
            children = []
            for path in growing:
                for child in _pathlets.extend(graph, path):
                    if child.pieces not in seen and len(child.pieces) <= slots:
                        seen.add(child.pieces)
                        children.append(child)
            left = clock.remaining_candidates()
            if left is not None:  # each level also scores "stay" and the goal variants
                children = children[: max(0, left // pairs - 1 - len(graph.goals))]
            if not children:
                if pending:
                    best, _ = self._score(graph, pending, slots, best, clock, pairs, extras)
                break
            level_paths, frontier = children, children
            levels += 1
        report(
            candidates=clock.candidates,
            note=f"beam width {width}, {levels} levels past the first pathlet",
            depth_reached=levels,
        )
        _, row, _ = best
        candidates = _pathlets.to_path_set(graph, [], slots)
        if row is not None:
            candidates = row if row.labels[0] == "stay" else candidates.concat(row)
        view = _pathlets.with_robot_paths(graph, candidates)
        scored = state_costs(view)
        return view.plan(scored.argmin(), backend=self.name)

    def _score(self, graph, levels, slots, best, clock, pairs, extras=None):
        # Each level's paths also get their goal-directed variants (graph.goals), and
        # ``extras`` (built candidates) come last: the beam never ranks or grows those,
        # they only compete for the best. The order returned ranks the last level's paths.
        paths = [p for level in levels for p in level]
        candidates = _pathlets.to_path_set(
            graph, paths, slots, with_goals=True, groups=[len(level) for level in levels]
        )
        if extras is not None:
            extras = extras.select(
                [i for i, x in enumerate(extras.labels) if x not in candidates.labels]
            )
            candidates = candidates.concat(extras)
        view = _pathlets.with_robot_paths(graph, candidates)
        scored = state_costs(view)
        clock.charge(len(candidates) * pairs)
        per_path = scored.per_robot_path()
        i = int(np.argmin(per_path))
        if per_path[i] < best[0]:
            best = (float(per_path[i]), candidates.select([i]), None)
        first = 1 + len(paths) - len(levels[-1])  # 0 is "stay"
        order = np.argsort(per_path[first : len(paths) + 1], kind="stable")
        return best, order


def _reduced(
    graph: GroundingGraph, order: list[str]
) -> list[list[tuple[tuple[int, ...], np.ndarray]]]:
    # For each factor and each number of assigned variables, its cost minimised over the
    # variables not yet assigned: (positions of its assigned variables, table over them).
    reduced = []
    for factor in graph.factors:
        cost = 0.0 - np.asarray(graph.log_table(factor), dtype=float)
        rows = []
        for assigned in range(len(order) + 1):
            keep = [i for i, v in enumerate(factor.variables) if order.index(v) < assigned]
            drop = tuple(i for i in range(len(factor.variables)) if i not in keep)
            table = cost.min(axis=drop) if drop else cost
            positions = tuple(order.index(factor.variables[i]) for i in keep)
            rows.append((positions, table))
        reduced.append(rows)
    return reduced


def variable_beam(graph: GroundingGraph, width: int, clock: BudgetClock) -> dict[str, int]:
    """Beam search over the variables of any graph; the best full assignment found.

    When the budget runs out, the remaining variables are assigned greedily (width 1).

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(0), variables=3, factors=3)
    >>> a = variable_beam(g, 27, Budget().start())
    >>> g.cost(a) == g.best_plan_exhaustive().cost
    True
    """
    # Large domains first: they are the ones a narrow beam must not commit to blindly.
    order = sorted(graph.variables, key=lambda v: -graph.variables[v].size)
    reduced = _reduced(graph, order)
    beam = np.zeros((1, 0), dtype=int)
    for step, name in enumerate(order):
        size = graph.variables[name].size
        keep = width if not clock.exhausted() else 1
        grown = np.concatenate(
            [np.repeat(beam, size, axis=0), np.tile(np.arange(size), len(beam))[:, None]], axis=1
        )
        score = np.zeros(len(grown))
        for rows in reduced:
            positions, table = rows[step + 1]
            score = score + (table[tuple(grown[:, p] for p in positions)] if positions else table)
        clock.charge(len(grown))
        chosen = np.argsort(score, kind="stable")[:keep]
        beam = grown[chosen]
    return {name: int(beam[0, i]) for i, name in enumerate(order)}
