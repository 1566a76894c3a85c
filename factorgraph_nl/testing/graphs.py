"""Small graphs and worlds for tests, doctests and backend conformance."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.control.graph_building import build_graph
from factorgraph_nl.graph.factors import TableFactor
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.graph.variables import Variable
from factorgraph_nl.sdc import SDC, Phrase

__all__ = ["corridor_world", "example_graph", "random_graph", "sdc"]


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
    from factorgraph_nl.candidates.breadth_first import CandidateConfig

    return build_graph(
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
