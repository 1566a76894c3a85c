"""Helpers for tests and backend conformance: a reference optimum and small graphs.

- :func:`exhaustive_argmin`: the exact optimum of any (small) graph by broadcasting every
  factor table over the joint space. Every backend must agree with it.
- :func:`random_graph`: seeded random graphs of table factors, for property tests.
- :func:`corridor_world`: a tiny synthetic world (a corridor with a side branch, three
  places, one object) that builds in well under a second.
- :func:`sdc`: an SDC from plain words, without the language front end.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.errors import GraphError
from factorgraph_nl.factors import TableFactor
from factorgraph_nl.graph import GroundingGraph
from factorgraph_nl.inference._scoring import correspondence_groups
from factorgraph_nl.plan import Plan
from factorgraph_nl.sdc import SDC, Phrase
from factorgraph_nl.variables import Variable

__all__ = [
    "corridor_world",
    "exact_argmin",
    "example_graph",
    "exhaustive_argmin",
    "joint_cost_table",
    "random_graph",
    "sdc",
]


def _cost_on_axes(graph: GroundingGraph, factor, axes: list[str]) -> np.ndarray:
    """Minus the factor's table, transposed and expanded onto ``axes``."""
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
        total = total + _cost_on_axes(graph, factor, names)
    return total


def exhaustive_argmin(graph: GroundingGraph, max_entries: int = 10**7) -> Plan:
    """The exact minimum-cost plan (first in C order among ties).

    Examples
    --------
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


def exact_argmin(graph: GroundingGraph, max_entries: int = 10**7) -> Plan:
    """The exact optimum, eliminating each group of correspondence variables first.

    Φ of one SDC touches only that SDC's factors, so for every joint state the best Φ is
    found SDC by SDC (Alg. 1's inner minimisation), and only the state variables are
    searched jointly. Same optimum as :func:`exhaustive_argmin`, on far larger graphs.

    Examples
    --------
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
            cost = cost + _cost_on_axes(graph, factor, axes)
            in_groups.add(factor.name)
        flat = cost.reshape((*shape, -1))
        best = flat.argmin(axis=-1)
        total = total + np.take_along_axis(flat, best[..., None], axis=-1)[..., 0]
        choices.append((corr, best, cost.shape[len(states) :]))
    for factor in graph.factors:
        if factor.name not in in_groups:
            total = total + _cost_on_axes(graph, factor, states)
    state_index = np.unravel_index(int(np.argmin(total)), shape) if states else ()
    assignment = {v: int(i) for v, i in zip(states, state_index, strict=True)}
    for corr, best, corr_shape in choices:
        picked = np.unravel_index(int(best[tuple(state_index)]), corr_shape)
        assignment.update({v: int(i) for v, i in zip(corr, picked, strict=True)})
    return graph.plan(assignment, backend="exact")


def example_graph() -> GroundingGraph:
    """A small graph for examples: "follow the person" then "go to the kitchen".

    On :func:`corridor_world`, robot at (2, 1), a person walking east from (4.2, 1).
    One graph per model variant is kept (its tables are computed once, with the families
    in use when it was built).

    Examples
    --------
    >>> g = example_graph()
    >>> [f.name for f in g.factors][:3]
    ['sdc0.figure', 'sdc0.verb', 'sdc0.landmark']
    """
    from factorgraph_nl.models.learned import current_variant

    return _example_graph(current_variant())


@functools.lru_cache(maxsize=8)
def _example_graph(variant: str) -> GroundingGraph:
    from factorgraph_nl.candidates import CandidateConfig

    return GroundingGraph.build(
        [sdc("follow", None, "the person"), sdc("go", "to", "the kitchen")],
        corridor_world(),
        history=[2.0, 1.0],
        people={"person": [[4.2, 1.0], [5.0, 1.0]]},
        candidates=CandidateConfig(depth=2, max_paths=12, horizon_seconds=15, max_person_paths=3),
        command="Follow the person, then go to the kitchen.",
    )


def random_graph(
    rng: np.random.Generator,
    *,
    variables: int = 3,
    factors: int = 3,
    max_size: int = 3,
    max_arity: int = 3,
    infeasible: float = 0.1,
) -> GroundingGraph:
    """A random graph of table factors (log-potentials in [-5, 0], some ``-inf``).

    Variables are ``v0``, ``v1``, ... with labels ``v0=0``, ...; factors ``f0``, ``f1``, ...
    Each variable is touched by at least one factor.

    Examples
    --------
    >>> g = random_graph(np.random.default_rng(0), variables=2, factors=2)
    >>> sorted(g.variables), [f.name for f in g.factors]
    (['v0', 'v1'], ['f0', 'f1'])
    """
    made = [
        Variable(
            f"v{i}",
            "state" if i == 0 else "correspondence",
            tuple(f"v{i}={j}" for j in range(int(rng.integers(1, max_size + 1)))),
        )
        for i in range(variables)
    ]
    kinds = ("figure", "verb", "relation", "landmark", "prior")
    made_factors = []
    for j in range(max(factors, 1)):
        arity = int(rng.integers(1, min(max_arity, variables) + 1))
        touched = [int(i) for i in rng.choice(variables, size=arity, replace=False)]
        if j < variables and j not in touched:
            touched[0] = j  # cover every variable
        touched = list(dict.fromkeys(touched))
        shape = tuple(made[i].size for i in touched)
        table = rng.uniform(-5.0, 0.0, size=shape)
        table[rng.random(shape) < infeasible] = -np.inf
        made_factors.append(
            TableFactor(
                f"f{j}", kinds[j % len(kinds)], j % 3, tuple(f"v{i}" for i in touched), table=table
            )
        )
    return GroundingGraph(made, made_factors)


def sdc(
    verb: str | None = None,
    relation: str | None = None,
    landmark: str | None = None,
    figure: str | None = None,
    *,
    refers_to: str | None = None,
) -> SDC:
    """An SDC from plain words (spans are made up), for tests and examples.

    Examples
    --------
    >>> sdc("go", "to", "the kitchen").to_json()
    {'figure': 'you', 'verb': 'go', 'relation': 'to', 'landmark': 'the kitchen'}
    """

    def phrase(text: str | None) -> Phrase | None:
        return None if text is None else Phrase(text, 0, len(text))

    return SDC(
        figure=phrase(figure),
        verb=phrase(verb),
        relation=phrase(relation),
        landmark=phrase(landmark),
        verb_lemma=verb,
        verb_name=verb,
        relation_name=relation,
        landmark_refers_to=refers_to,
    )


@dataclass(eq=False)
class _SyntheticWorld:
    name: str
    map: Any
    roadmap: Any
    places: Any
    visibility: Any = None

    def summary(self) -> str:
        return f"{self.name}: synthetic corridor world"


@functools.lru_cache(maxsize=1)
def corridor_world() -> Any:
    """A 20 m x 2 m corridor with a branch north at x = 10 m; office, kitchen, lounge.

    The office spans x 0-4 m and the kitchen x 16-20 m of the corridor (y 0-2 m); the
    lounge is the top of the branch (y 4-6 m). A refrigerator stands in the kitchen.

    Examples
    --------
    >>> world = corridor_world()
    >>> world.places.names(), len(world.roadmap.pathlets) >= 3
    (['office', 'kitchen', 'lounge'], True)
    """
    from factorgraph_nl.world.maps import OccupancyMap
    from factorgraph_nl.world.places import Place, Places, SceneObject
    from factorgraph_nl.world.roadmap import build_roadmap

    grid = np.full((62, 202), 100, dtype=np.int8)
    grid[1:21, 1:201] = 0  # corridor: y 0.1-2.1 m, x 0.1-20.1 m
    grid[21:61, 91:111] = 0  # branch: x 9.1-11.1 m, up to y 6.1 m
    occupancy = OccupancyMap.from_array(grid, resolution=0.1, name="corridor")
    roadmap = build_roadmap(occupancy)
    places = Places(
        (
            Place.from_polygon("office", [[0, 0], [4, 0], [4, 2.2], [0, 2.2]]),
            Place.from_polygon(
                "kitchen", [[16, 0], [20.2, 0], [20.2, 2.2], [16, 2.2]], ("break room",)
            ),
            Place.from_polygon("lounge", [[9, 4], [11.2, 4], [11.2, 6.2], [9, 6.2]]),
        ),
        (SceneObject("refrigerator 1", "refrigerator", np.array([19.0, 1.5])),),
        "",
    )
    visibility = None
    try:
        from factorgraph_nl.world.visibility import Visibility

        visibility = Visibility(occupancy)
    except Exception:  # the visibility module is optional for these tests
        visibility = None
    try:
        from factorgraph_nl.world import World

        return World("corridor", occupancy, roadmap, places, visibility)
    except ImportError:
        return _SyntheticWorld("corridor", occupancy, roadmap, places, visibility)


from factorgraph_nl.conformance import check_backend  # noqa: E402, F401  (re-exported)
