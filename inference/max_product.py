"""Max-product in log space (max-sum) over pathlets, and exact scoring of what it finds.

On a graph built from a command the robot's path is a chain of pathlet variables, and
every plan is scored exactly, with every factor of the graph, as enumeration scores
candidates (every person path, Φ minimised per SDC). A plan comes from, in order:

1. the graph's own candidates (breadth-first, built, goal-directed): it never returns a
   plan enumeration would beat;
2. max-sum over the chain (:func:`~factorgraph_nl.inference._chain.solve_chain`, "which
   SDCs are grounded so far" in the state): the ``rescore`` cheapest chain paths for the
   SDCs whose relation decomposes over pathlets (figure the robot, landmark a place, an
   object or absent, grounded on one pathlet), exact for those factors and the dead-end
   reversals of the prior;
3. refinement around the cheapest paths found: each cut short after some of its
   pathlets and continued by the chain's cheapest continuation
   (:mod:`~factorgraph_nl.inference._completion`, backward max-sum over the pathlets
   with the distance left), and every sequence one pathlet longer, shorter or beside it,
   round after round until a round gains less than ``refine_gain`` nats.

Every factor that does not decompose (the verb factors, which score a whole robot path
against a whole person path; relations on the whole path or on a person; the clearance
factor against every observed person; the timed prior) is part of the exact score of
every path of steps 1-3, with the person paths minimised exactly: it ranks the paths, it
does not propose them. So the plan is exact over the paths it scores, which include
every one enumeration scores; it is not exact over every pathlet sequence (docs/
inference.md says which it leaves out, and why). It plans every built graph
(``can_run`` is True).

On a graph of plain tables (no paths) it is exact variable elimination (min-sum with
back-pointers, greedy smallest-table order), refused when a table would exceed
``max_table`` entries.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.errors import BackendError
from factorgraph_nl.inference import _pathlets
from factorgraph_nl.inference._chain import decomposable_sdcs, solve_chain
from factorgraph_nl.inference._refine import PathPool
from factorgraph_nl.inference._scoring import state_costs
from factorgraph_nl.inference.enumerate import has_paths, person_pairs
from factorgraph_nl.inference.registry import UNLIMITED, Budget, backend, report

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.plan import Plan

__all__ = ["MaxProduct", "eliminate"]


@backend("max_product")
@dataclass
class MaxProduct:
    """Max-sum over the pathlet chain (built graphs) or variable elimination (tables).

    Parameters
    ----------
    horizon : int
        Pathlets in the forward chain after the first move (continuations are bounded by
        the distance the robot can drive in the graph's horizon instead).
    rescore : int
        Chain paths scored exactly with every factor.
    max_table : int
        Largest intermediate table variable elimination may build.
    refine_width : int
        Cheapest paths whose pathlet neighbours each refinement round scores.
    refine_rounds : int
        Most refinement rounds.
    refine_cuts : int
        Cut points per path from which a refinement round continues it by the chain.
    refine_gain : float
        A refinement round that lowers the best cost by less (nats) gains nothing.
    refine_per_length : int
        Also the cheapest paths of each number of pathlets that refinement expands.
    refine_patience : int
        Refinement stops after this many rounds in a row that gain nothing.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph, random_graph
    >>> g = random_graph(np.random.default_rng(3), variables=4, factors=5)
    >>> MaxProduct().plan(g).cost == g.best_plan_exhaustive().cost
    True
    >>> MaxProduct(horizon=6).plan(example_graph()).assignment["landmark[1]"]
    'kitchen'
    """

    name: str = "max_product"
    horizon: int = 30
    rescore: int = 64
    max_table: int = 10**7
    refine_width: int = 8
    refine_rounds: int = 8
    refine_cuts: int = 8
    refine_gain: float = 1e-3
    refine_per_length: int = 0
    refine_patience: int = 1

    def can_run(self, graph: GroundingGraph) -> bool | str:
        """True, or why variable elimination would be too big here (built graphs: always True).

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world, sdc
        >>> from factorgraph_nl.control import build_graph
        >>> from factorgraph_nl.candidates.breadth_first import CandidateConfig
        >>> g = build_graph([sdc("follow", None, "the person")], corridor_world(),
        ...     history=[2.0, 1.0], people={"person": [[5.0, 1.0]]},
        ...     candidates=CandidateConfig(depth=2, max_paths=10, horizon_seconds=8))
        >>> MaxProduct().can_run(g)  # no SDC decomposes, and it still plans
        True
        """
        if has_paths(graph):
            return True
        biggest = _elimination_order(graph)[1]
        if biggest > self.max_table:
            return (
                f"max_product: elimination needs a table of {biggest} entries (> {self.max_table})"
            )
        return True

    def plan(self, graph: GroundingGraph, *, budget: Budget = UNLIMITED) -> Plan:
        """The max-sum plan (see the module docstring for what is exact).

        Examples
        --------
        >>> from factorgraph_nl.testing import random_graph
        >>> MaxProduct().plan(random_graph(np.random.default_rng(0))).backend
        'max_product'
        """
        ok = self.can_run(graph)
        if ok is not True:
            raise BackendError("max_product cannot plan on this graph", value=ok, fix="use beam")
        if not has_paths(graph):
            assignment = eliminate(graph)
            report(candidates=0, note="exact variable elimination")
            return graph.plan(assignment, backend=self.name)
        clock = budget.start()
        pool = PathPool(graph, clock, person_pairs(graph))
        # 1. The graph's own candidates, exactly as enumerate scores them: nothing
        #    enumeration would find is missed.
        pool.score_set(graph.paths("robot_path"), view=graph)
        # The first moves again, with the goal-directed variants of each (graph.goals).
        pool.score_set(_pathlets.to_path_set(graph, _pathlets.roots(graph), 1, with_goals=True))
        # 2. The chain's best paths for the SDCs that decompose over pathlets.
        sdcs = decomposable_sdcs(graph)
        chained = 0
        if sdcs and not clock.exhausted():
            chain = solve_chain(graph, sdcs, horizon=self.horizon)
            count = self.rescore
            left = clock.remaining_candidates()
            if left is not None:
                count = max(1, min(count, left // pool.pairs - 1))
            paths, seen = [], set()
            for depth, state, mask in chain.best_states(4 * count):
                if len(paths) >= count:
                    break
                path = chain.path(graph, depth, state, mask)
                if path.pieces and path.pieces not in seen:
                    seen.add(path.pieces)
                    paths.append(path)
            chained = len(paths)
            pool.score_prefixes(paths)
        # 3. Around the cheapest paths: the chain's continuations of each of their
        #    prefixes, and every pathlet sequence one step away, until neither is cheaper.
        rounds = idle = 0
        for _ in range(self.refine_rounds):
            if clock.exhausted() or idle >= self.refine_patience:
                break
            before = pool.best_cost
            if sdcs:
                pool.complete(sdcs, width=self.refine_width, cuts=self.refine_cuts)
            pool.refine(self.refine_width, 1, per_length=self.refine_per_length)
            rounds += 1
            idle = 0 if pool.best_cost < before - self.refine_gain else idle + 1
        report(
            candidates=clock.candidates,
            note=f"{pool.scored} robot paths scored with every factor (the graph's own, "
            f"{chained} chain paths for SDCs {sdcs}, {rounds} rounds of refinement)",
        )
        row = pool.best_row
        if row is None:  # every path impossible: the graph's own plan, at infinite cost
            return graph.plan(state_costs(graph).argmin(), backend=self.name)
        depth = max(row.depth, 1)
        base = _pathlets.to_path_set(graph, [], depth)
        row = row.with_depth(depth)
        candidates = row if row.labels[0] == "stay" else base.concat(row)
        view = _pathlets.with_robot_paths(graph, candidates)
        return view.plan(state_costs(view).argmin(), backend=self.name)


def _elimination_order(graph: GroundingGraph) -> tuple[list[str], int]:
    scopes = [set(f.variables) for f in graph.factors]
    sizes = {v: var.size for v, var in graph.variables.items()}
    order, biggest = [], 1
    remaining = set(graph.variables)
    while remaining:

        def table_size(v: str, scopes: list[set[str]] = scopes) -> int:
            joined = set().union(*(s for s in scopes if v in s)) | {v}
            return int(np.prod([sizes[u] for u in joined], dtype=float))

        v = min(sorted(remaining), key=table_size)
        biggest = max(biggest, table_size(v))
        joined = set().union(*(s for s in scopes if v in s)) - {v}
        scopes = [s for s in scopes if v not in s] + [joined]
        order.append(v)
        remaining.discard(v)
    return order, biggest


def eliminate(graph: GroundingGraph) -> dict[str, int]:
    """Exact min-sum variable elimination; the optimal assignment as indices.

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(7), variables=4, factors=6)
    >>> g.cost(eliminate(g)) == g.best_plan_exhaustive().cost
    True
    """
    # Each factor: (variables, cost table with one axis per variable).
    tables = [
        (tuple(f.variables), 0.0 - np.asarray(graph.log_table(f), dtype=float))
        for f in graph.factors
    ]
    order, _ = _elimination_order(graph)
    eliminated = []
    for v in order:
        touching = [t for t in tables if v in t[0]]
        tables = [t for t in tables if v not in t[0]]
        scope = sorted(set().union(*(set(s) for s, _ in touching)) | {v})
        joint = np.zeros([graph.variables[u].size for u in scope])
        for variables, table in touching:
            joint = joint + _expand(table, variables, scope)
        axis = scope.index(v)
        rest = tuple(u for u in scope if u != v)
        eliminated.append((v, rest, np.argmin(joint, axis=axis)))
        tables.append((rest, np.min(joint, axis=axis)))
    assignment: dict[str, int] = {}
    for v, rest, best in reversed(eliminated):
        assignment[v] = int(best[tuple(assignment[u] for u in rest)])
    return assignment


def _expand(table: np.ndarray, variables: tuple[str, ...], scope: list[str]) -> np.ndarray:
    order = sorted(range(len(variables)), key=lambda i: scope.index(variables[i]))
    moved = np.transpose(table, order) if variables else table
    shape = [1] * len(scope)
    for i in order:
        shape[scope.index(variables[i])] = table.shape[i]
    return moved.reshape(shape)
