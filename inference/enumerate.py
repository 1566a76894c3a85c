"""The paper's Algorithm 1: score every (robot path, person path, Φ) candidate.

Candidate paths are the graph's own: breadth-first extensions of pathlets from the
current state, for the robot and for each person, up to ``CandidateConfig.depth`` or
``CandidateConfig.max_paths`` (the paper searched 400-1000). Two implementations:

- :class:`Enumerate` (registered as ``enumerate``): numpy over the factor tables. For
  each SDC, the minimum over Φ (objects or places, and the pathlet of the robot's path
  that grounds the relation) is one broadcast ``argmin`` over every candidate at once;
  the relation table holds each path piece's score once per planning step (the paper's
  per-pathlet cache). Under a budget it scores the robot's candidates in breadth-first
  order, chunk by chunk, and returns the best plan so far.
- :func:`alg1_loop`: Alg. 1 as written, a plain Python loop over candidate pairs that
  calls the factor families on one pair at a time. It is the benchmark's baseline and a
  test checks it reaches the same optimum; it is not a registered backend.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import dataclass
from types import MappingProxyType
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.inference import _pathlets
from factorgraph_nl.inference._scoring import correspondence_groups, state_costs
from factorgraph_nl.inference.registry import UNLIMITED, Budget, backend, report

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.plan import Plan

__all__ = ["Enumerate", "alg1_loop", "has_paths", "person_pairs"]

_FIRST_CHUNK = 64  # robot paths scored before the time per path is known


def has_paths(graph: GroundingGraph) -> bool:
    """Whether ``graph`` was built from a command (it has candidate paths to re-select).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph, random_graph
    >>> has_paths(example_graph()), has_paths(random_graph(np.random.default_rng(0)))
    (True, False)
    """
    return getattr(graph, "_evidence", None) is not None and "robot_path" in graph.variables


def person_pairs(graph: GroundingGraph) -> int:
    """How many joint person paths go with each robot path (1 without people).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> person_pairs(example_graph())
    3
    """
    sizes = [
        v.size for v in graph.variables.values() if v.kind == "state" and v.name != "robot_path"
    ]
    return int(np.prod(sizes, dtype=float)) if sizes else 1


def _joint_states(graph: GroundingGraph) -> int:
    return math.prod(v.size for v in graph.variables.values() if v.kind == "state")


@backend("enumerate")
@dataclass
class Enumerate:
    """Exact over the graph's candidates: every joint state scored, Φ minimised per SDC.

    Parameters
    ----------
    max_joint_states : int
        can_run refuses graphs with more joint (robot, person) states than this.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> plan = Enumerate().plan(g)
    >>> plan.cost == g.best_plan_exhaustive().cost
    True
    >>> Enumerate().plan(g, budget=Budget(max_candidates=6)).assignment["robot_path"] in (
    ...     g.variables["robot_path"].labels[:2])
    True
    """

    name: str = "enumerate"
    max_joint_states: int = 2 * 10**6
    #: Honours event variables: a clause held back by its condition stays put
    #: (:mod:`factorgraph_nl.graph.events`).
    plans_events: bool = True

    def can_run(self, graph: GroundingGraph) -> bool | str:
        """True, or why the joint state space is too large.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> Enumerate(max_joint_states=5).can_run(example_graph())
        'enumerate scores 39 joint states; its limit is 5 (use beam or max_product)'
        """
        joint = _joint_states(graph)
        if joint > self.max_joint_states:
            return (
                f"enumerate scores {joint} joint states; its limit is "
                f"{self.max_joint_states} (use beam or max_product)"
            )
        return True

    def plan(self, graph: GroundingGraph, *, budget: Budget = UNLIMITED) -> Plan:
        """The best plan over the graph's candidates within ``budget``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> Enumerate().plan(example_graph()).backend
        'enumerate'
        """
        unlimited = budget.max_seconds is None and budget.max_candidates is None
        if unlimited or not has_paths(graph):
            scored = state_costs(graph)
            report(candidates=_joint_states(graph), note="all candidates")
            return graph.plan(scored.argmin(), backend=self.name)
        return self._anytime(graph, budget)

    def _anytime(self, graph: GroundingGraph, budget: Budget) -> Plan:
        clock = budget.start()
        robot = graph.paths("robot_path")
        pairs = person_pairs(graph)
        best_cost, best = math.inf, None
        start, chunk = 0, _FIRST_CHUNK
        while start < len(robot):
            left = clock.remaining_candidates()
            size = chunk if left is None else min(chunk, max(1, left // pairs))
            index = np.arange(start, min(start + size, len(robot)))
            view = _pathlets.with_robot_paths(graph, robot.select(index))
            scored = state_costs(view)
            assignment = scored.argmin()
            cost = view.cost(assignment)
            if best is None or cost < best_cost:
                best_cost, best = cost, (view, assignment)
            clock.charge(len(index) * pairs)
            start += len(index)
            if clock.exhausted():
                break
            if budget.max_seconds is not None:
                per_path = clock.elapsed() / start
                room = (budget.max_seconds - clock.elapsed()) / max(per_path, 1e-9)
                chunk = int(max(16, min(4 * chunk, room)))
            else:
                chunk *= 2
        done = "all candidates" if start >= len(robot) else f"{start} of {len(robot)} robot paths"
        report(candidates=clock.candidates, note=done)
        # Evaluated on the chunk that holds it (the full graph's tables were never needed),
        # with indices into the full graph's labels.
        view, assignment = best
        plan = view.plan(assignment, backend=self.name)
        indices = {v: graph.variables[v].index(label) for v, label in plan.assignment.items()}
        return dataclasses.replace(plan, indices=MappingProxyType(indices))


def _single(graph: GroundingGraph, robot_index: int, person_index: dict[str, int]):
    people = {
        name: paths.select([person_index[f"person_path[{name}]"]])
        for name, paths in graph.evidence.person_paths.items()
        if f"person_path[{name}]" in person_index
    }
    robot = graph.paths("robot_path").select([robot_index])
    view = graph.with_candidates(robot=robot, people=people)
    if set(view.variables) != set(graph.variables):  # a subgraph: the same SDCs again
        view = view.subgraph({f.sdc for f in graph.factors if f.sdc is not None})
    return view


def alg1_loop(graph: GroundingGraph, *, max_pairs: int | None = None) -> Plan:
    """Algorithm 1 as written: a Python loop over (robot path, person path) pairs.

    For each pair, each SDC's cost is its factors' tables computed afresh for that one
    pair (the families called on single paths), minimised over Φ (objects or places,
    and the pathlet of the robot's path); then the prior is added and the minimum kept.
    The benchmark's baseline; ``max_pairs`` stops early (first pairs in BFS order).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> abs(alg1_loop(g).cost - Enumerate().plan(g).cost) < 1e-9
    True
    """
    g = graph
    g.tables()  # Φ-only tables (phrases against entities) are shared by every pair
    people = [v for v, var in g.variables.items() if var.kind == "state" and v != "robot_path"]
    groups = correspondence_groups(g)
    grouped = {f.name for _, factors in groups for f in factors}
    rest = [f for f in g.factors if f.name not in grouped]
    min_cost, min_state = math.inf, None
    pairs = itertools.product(
        range(g.variables["robot_path"].size), *(range(g.variables[p].size) for p in people)
    )
    for count, (r, *p) in enumerate(pairs):
        if max_pairs is not None and count >= max_pairs:
            break
        person_index = dict(zip(people, p, strict=True))
        view = _single(g, r, person_index)
        cost, phi = 0.0, {}
        for corr, factors in groups:  # one SDC: min over its Φ
            shape = tuple(view.variables[v].size for v in corr)
            best_sdc, best_phi = math.inf, None
            for values in itertools.product(*(range(n) for n in shape)):
                at = dict(zip(corr, values, strict=True))
                sdc_cost = 0.0
                for factor in factors:
                    table = view.log_table(factor)
                    key = tuple(at.get(v, 0) for v in factor.variables)
                    sdc_cost -= float(table[key])
                if sdc_cost < best_sdc:
                    best_sdc, best_phi = sdc_cost, at
            cost += best_sdc
            phi.update(best_phi or {})
        for factor in rest:  # the prior -log p(r_i, p_i, objs)
            cost -= float(view.log_table(factor)[(0,) * len(factor.variables)])
        if cost < min_cost:
            min_cost, min_state = cost, {"robot_path": r, **person_index, **phi}
    return g.plan(min_state, backend="alg1_loop")
