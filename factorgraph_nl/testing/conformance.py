"""Backend conformance: does a backend find the exhaustive optimum on small random graphs?

:func:`check_backend` is what the test suite runs on every registered backend, and what a
third party runs on theirs::

    from factorgraph_nl.testing import check_backend
    report = check_backend(MyBackend())   # AssertionError with a clear message if not

The graphs are plain tables (no candidate paths), so every backend searches exactly the
same space as exhaustive enumeration: :func:`~factorgraph_nl.testing.random_graph`
graphs of varied shape, and "grounding-shaped" graphs laid out like a built graph (a
robot and a person state variable; per SDC a figure, landmark and segment variable
with figure, verb, relation and landmark factors; the priors).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from factorgraph_nl.graph.factors import TableFactor
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.graph.variables import Variable

__all__ = ["ConformanceReport", "check_backend", "conformance_graphs", "grounding_shaped_graph"]


@dataclass
class ConformanceReport:
    """What :func:`check_backend` found.

    Examples
    --------
    >>> ConformanceReport("x").ran
    0
    """

    backend: str
    ran: int = 0
    skipped: list[str] = field(default_factory=list)
    max_error: float = 0.0

    def summary(self) -> str:
        """One line: graphs run, skipped and the largest cost difference.

        Examples
        --------
        >>> ConformanceReport("x", ran=3).summary()
        'x: 3 graphs equal to exhaustive enumeration (max |cost difference| 0), 0 skipped'
        """
        return (
            f"{self.backend}: {self.ran} graphs equal to exhaustive enumeration "
            f"(max |cost difference| {self.max_error:.3g}), {len(self.skipped)} skipped"
        )


def grounding_shaped_graph(rng: np.random.Generator, *, sdcs: int = 2) -> GroundingGraph:
    """Random tables laid out like a built graph (robot, person, per-SDC Φ and factors).

    Examples
    --------
    >>> g = grounding_shaped_graph(np.random.default_rng(0), sdcs=1)
    >>> sorted(v.kind for v in g.variables.values())[:2], [f.kind for f in g.factors][:2]
    (['correspondence', 'correspondence'], ['figure', 'verb'])
    """

    def labels(name: str, size: int) -> tuple[str, ...]:
        return tuple(f"{name}={i}" for i in range(size))

    def table(shape: tuple[int, ...]) -> np.ndarray:
        values = rng.uniform(-6.0, 0.0, size=shape)
        values[rng.random(shape) < 0.1] = -np.inf
        return values

    robot = Variable("robot_path", "state", labels("r", int(rng.integers(2, 7))))
    person = Variable("person_path[person]", "state", labels("p", int(rng.integers(1, 4))))
    variables, factors = [robot, person], []
    for k in range(sdcs):
        figure = Variable(f"figure[{k}]", "correspondence", labels("f", int(rng.integers(1, 3))))
        landmark = Variable(
            f"landmark[{k}]", "correspondence", labels("l", int(rng.integers(1, 4)))
        )
        segment = Variable(f"segment[{k}]", "correspondence", labels("s", int(rng.integers(1, 4))))
        variables += [figure, landmark, segment]
        scopes = {
            "figure": (figure,),
            "verb": (figure, landmark, robot, person),
            "relation": (figure, landmark, segment, robot),
            "landmark": (landmark,),
        }
        for kind, scope in scopes.items():
            factors.append(
                TableFactor(
                    f"sdc{k}.{kind}",
                    kind,
                    k,
                    tuple(v.name for v in scope),
                    table=table(tuple(v.size for v in scope)),
                )
            )
    for mover in (robot, person):
        prior = rng.uniform(-3.0, 0.0, size=mover.size)
        factors.append(
            TableFactor(f"prior.{mover.name}", "prior", None, (mover.name,), table=prior)
        )
    return GroundingGraph(variables, factors, title="grounding-shaped random graph")


def conformance_graphs(n_graphs: int = 20, seed: int = 0) -> list[GroundingGraph]:
    """The graphs :func:`check_backend` uses: half random, half grounding-shaped.

    Examples
    --------
    >>> len(conformance_graphs(4))
    4
    """
    rng = np.random.default_rng(seed)
    graphs = []
    from factorgraph_nl.testing.graphs import random_graph

    for i in range(n_graphs):
        if i % 2 == 0:
            graphs.append(
                random_graph(
                    rng,
                    variables=int(rng.integers(1, 6)),
                    factors=int(rng.integers(1, 7)),
                    max_size=int(rng.integers(2, 5)),
                    infeasible=float(rng.choice([0.0, 0.1, 0.3])),
                )
            )
        else:
            graphs.append(grounding_shaped_graph(rng, sdcs=int(rng.integers(1, 4))))
    return graphs


def _invariants(graph: GroundingGraph, plan: Any, where: str) -> None:
    if set(plan.assignment) != set(graph.variables):
        raise AssertionError(f"{where}: the plan assigns {sorted(plan.assignment)}")
    for name, label in plan.assignment.items():
        if label not in graph.variables[name].labels:
            raise AssertionError(f"{where}: label {label!r} is not one of {name}'s")
    total = math.fsum(plan.factor_costs.values())
    if not (plan.cost == total or (math.isinf(plan.cost) and math.isinf(total))):
        raise AssertionError(f"{where}: cost {plan.cost} != sum of factor costs {total}")
    again = graph.cost(dict(plan.assignment))
    if not (again == plan.cost or (math.isinf(again) and math.isinf(plan.cost))):
        raise AssertionError(
            f"{where}: the graph costs the assignment {again}, plan says {plan.cost}"
        )
    states = np.asarray(plan.robot_states)
    if states.ndim != 2 or states.shape[1] != 2:
        raise AssertionError(f"{where}: robot_states has shape {states.shape}, not (F, 2)")


def check_backend(backend: Any, *, n_graphs: int = 20, seed: int = 0) -> ConformanceReport:
    """Check ``backend`` against exhaustive enumeration on small random graphs.

    The plan's cost must equal the exhaustive optimum to 1e-9 (ties may pick other
    assignments), cost must be the sum of the factor costs, labels valid and states
    (F, 2). Graphs the backend's ``can_run`` refuses are skipped, but refusing every
    graph fails. Raises AssertionError saying which graph and what differs.

    Examples
    --------
    >>> from factorgraph_nl.inference.registry import get_backend
    >>> check_backend(get_backend("enumerate"), n_graphs=4).ran
    4
    """
    from factorgraph_nl.errors import BackendError
    from factorgraph_nl.inference.registry import Budget, can_run, run_backend

    if n_graphs < 1:
        raise BackendError("check_backend needs graphs", value=n_graphs, fix="pass n_graphs >= 1")

    name = getattr(backend, "name", type(backend).__name__)
    report = ConformanceReport(name)
    for i, graph in enumerate(conformance_graphs(n_graphs, seed)):
        where = f"backend {name!r}, conformance graph {i} (seed {seed}): {graph!r}"
        ok, reason = can_run(backend, graph)
        if not ok:
            report.skipped.append(f"graph {i}: {reason}")
            continue
        try:
            plan = run_backend(backend, graph, Budget())
        except Exception as err:  # say on which graph, whatever went wrong
            raise AssertionError(f"{where}: {type(err).__name__}: {err}") from err
        _invariants(graph, plan, where)
        best = graph.best_plan_exhaustive().cost
        error = 0.0 if math.isinf(best) and math.isinf(plan.cost) else abs(plan.cost - best)
        if not error <= 1e-9:
            raise AssertionError(f"{where}: cost {plan.cost!r}, exhaustive optimum {best!r}")
        report.ran += 1
        report.max_error = max(report.max_error, error)
    if report.ran == 0:
        raise AssertionError(
            f"backend {name!r} refused every conformance graph: {report.skipped[:3]}"
        )
    return report


#: Clauses the built conformance graphs draw from: every verb, with and without relations.
BUILT_CLAUSES: tuple[tuple[str, str | None, str], ...] = (
    ("go", "to", "the kitchen"),
    ("go", "to", "the lounge"),
    ("go", "past", "the lounge"),
    ("go", "away from", "the office"),
    ("follow", None, "the person"),
    ("meet", None, "the person"),
    ("avoid", None, "the person"),
    ("bring", "to", "the kitchen"),
)


#: The same on the built-in Willow map (its places).
WILLOW_CLAUSES: tuple[tuple[str, str | None, str], ...] = (
    ("go", "to", "the kitchen"),
    ("go", "to", "the lobby"),
    ("go", "past", "the kitchen"),
    ("go", "away from", "the lobby"),
    ("follow", None, "the person"),
    ("meet", None, "the person"),
    ("avoid", None, "the person"),
    ("bring", "to", "the kitchen"),
)


def built_graphs(
    n_graphs: int = 12, seed: int = 0, *, world: str = "corridor"
) -> list[GroundingGraph]:
    """Graphs built from commands, with verb factors, on a small world or on Willow.

    One or two clauses (:data:`BUILT_CLAUSES`, or :data:`WILLOW_CLAUSES` with
    ``world="willow"``), a random start, a person walking or standing somewhere else, and
    shallow breadth-first candidates (one pathlet, at most four paths), so the best plan
    is usually a deeper path, which a search must find itself. The horizon is 5-9 s on
    the corridor world (3 to 8 pathlet sequences) and 14-21 s on Willow (about 100 to
    2,000), the person within 8 m there.

    Examples
    --------
    >>> [len(g.paths("robot_path")) > 1 for g in built_graphs(2)]
    [True, True]
    """
    from factorgraph_nl.candidates.breadth_first import CandidateConfig
    from factorgraph_nl.control import build_graph
    from factorgraph_nl.testing.graphs import corridor_world, sdc

    rng = np.random.default_rng(seed)
    if world == "willow":
        from factorgraph_nl.world import load_world

        place, clauses_from, seconds = load_world("willow"), WILLOW_CLAUSES, (14, 22)
    else:
        place, clauses_from, seconds = corridor_world(), BUILT_CLAUSES, (5, 10)
    pathlets = place.roadmap.pathlets
    graphs = []
    for _ in range(n_graphs):
        count = int(rng.integers(1, 3))
        clauses = [sdc(*clauses_from[j]) for j in rng.choice(len(clauses_from), count, False)]
        if world == "willow":
            line = np.asarray(pathlets[int(rng.integers(len(pathlets)))].polyline, float)
            start = line[len(line) // 2]
            near = [p for p in pathlets if np.linalg.norm(np.asarray(p.polyline)[0] - start) < 8]
            person = np.asarray(near[int(rng.integers(len(near)))].polyline, float)[0]
        else:
            start = np.array([rng.uniform(1.0, 19.0), 1.0])
            person = np.array([rng.uniform(1.0, 19.0), 1.0])
        config = CandidateConfig(
            depth=1,
            max_paths=4,
            horizon_seconds=float(rng.integers(*seconds)),
            max_person_paths=3,
        )
        walked = person + np.array([rng.uniform(-1.0, 1.0), 0.0])
        people = {"person": [person, walked]}
        graphs.append(
            build_graph(clauses, place, history=[start], people=people, candidates=config)
        )
    return graphs


def every_path_optimum(graph: GroundingGraph) -> float:
    """The least cost over the graph's candidates and every pathlet sequence it can plan.

    The graph's own candidates (breadth-first, built and goal-directed) and every pathlet
    sequence from the robot's first moves that starts within the horizon's reach, all
    scored exactly with every factor (every person path, Φ minimised): the optimum a
    search that grows its own paths must reach. (Goal-directed variants are made per
    candidate set, one per goal, so they are not part of this reference: a search may
    find a cheaper one.) Only for small roadmaps (it enumerates every sequence).

    Examples
    --------
    >>> g = built_graphs(1)[0]
    >>> from factorgraph_nl.inference.enumerate import Enumerate
    >>> every_path_optimum(g) <= Enumerate().plan(g).cost
    True
    """
    from factorgraph_nl.inference import _pathlets
    from factorgraph_nl.inference._scoring import state_costs

    reach = _pathlets.reach(graph)
    frontier, paths, seen = _pathlets.roots(graph), [], set()
    while frontier:
        fresh = [p for p in frontier if p.pieces and p.pieces not in seen]
        seen.update(p.pieces for p in fresh)
        paths += fresh
        frontier = [
            child
            for p in fresh + [p for p in frontier if not p.pieces]  # (a root at a node)
            if _pathlets.path_length(p) < reach
            for child in _pathlets.extend(graph, p)
        ]
    own = graph.paths("robot_path")
    grown = _pathlets.to_path_set(graph, paths, max(len(p.pieces) for p in paths))
    depth = max(own.depth, grown.depth)
    fresh = [i for i, label in enumerate(grown.labels) if label not in own.labels]
    robot = own.with_depth(depth).concat(grown.with_depth(depth).select(fresh))
    view = _pathlets.with_robot_paths(graph, robot)
    return float(state_costs(view).per_robot_path().min())


def check_built_graphs(
    backend: Any, *, n_graphs: int = 12, seed: int = 0, world: str = "corridor"
) -> ConformanceReport:
    """Check ``backend`` on :func:`built_graphs` (verb factors included).

    Its plan may cost no more (to 1e-9) than the least cost over the graph's candidates and
    every pathlet sequence (:func:`every_path_optimum`), hence never more than
    enumeration's; its cost must be the sum of its factors' costs. Raises AssertionError
    naming the graph.

    Examples
    --------
    >>> from factorgraph_nl.inference.registry import get_backend
    >>> check_built_graphs(get_backend("max_product"), n_graphs=2).ran
    2
    """
    from factorgraph_nl.inference.registry import Budget, run_backend

    name = getattr(backend, "name", type(backend).__name__)
    report = ConformanceReport(name)
    for i, graph in enumerate(built_graphs(n_graphs, seed, world=world)):
        where = f"backend {name!r}, built graph {i} on {world} (seed {seed}): {graph!r}"
        plan = run_backend(backend, graph, Budget())
        total = math.fsum(plan.factor_costs.values())
        if not abs(plan.cost - total) <= 1e-9:
            raise AssertionError(f"{where}: cost {plan.cost} != sum of factor costs {total}")
        best = every_path_optimum(graph)
        if not plan.cost <= best + 1e-9:
            raise AssertionError(f"{where}: cost {plan.cost!r}, optimum over every path {best!r}")
        report.ran += 1
        report.max_error = max(report.max_error, plan.cost - best)
    return report
