"""Robot paths beyond the graph's breadth-first candidates, built from the roadmap.

Beam search and max-product grow their own pathlet sequences and need them as a
:class:`~factorgraph_nl.world.paths.PathSet` the graph can score. Paths start exactly as the
graph's candidates do (join the nearest pathlet, travel part of it to a node, then
whole pathlets), through the same construction in :mod:`factorgraph_nl.candidates.breadth_first`, so
a path found here and one of the graph's with the same pathlets have the same label and
the same states.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.candidates import breadth_first as _candidates

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.world.paths import PathSet

__all__ = [
    "constructed",
    "extend",
    "path_length",
    "reach",
    "roots",
    "to_path_set",
    "with_robot_paths",
]


def roots(graph: GroundingGraph) -> list[Any]:
    """The robot's first moves: onto the nearest pathlet and along it to either end.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> len(roots(example_graph())) >= 1
    True
    """
    xy = graph.evidence.history[-1]
    return _candidates.start_prefixes(graph.world.roadmap, xy)


def extend(graph: GroundingGraph, path: Any) -> list[Any]:
    """Every one-pathlet extension of ``path`` (no straight reversal except at dead ends).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> all(len(c.pieces) == len(roots(g)[0].pieces) + 1 for c in extend(g, roots(g)[0]))
    True
    """
    return _candidates.extend_prefix(graph.world.roadmap, path, True)


def path_length(path: Any) -> float:
    """Arc length of a partial path (m).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> path_length(roots(example_graph())[0]) > 0
    True
    """
    if path.ends:
        return float(path.ends[-1])
    poly = np.vstack(path.parts)
    return float(np.linalg.norm(np.diff(poly, axis=0), axis=-1).sum())


def reach(graph: GroundingGraph) -> float:
    """How far the robot can travel within the graph's horizon (m).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> round(reach(example_graph()), 1)
    18.0
    """
    config = graph.config
    return config.robot_speed * config.dt * config.future_steps


def label(path: Any) -> str:
    """The candidate label of a path ("+12,-40"), as the graph's candidates are labelled.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> label(roots(g)[0]) in g.variables["robot_path"].labels
    True
    """
    return ",".join(f"{'+' if forward else '-'}{pid}" for pid, forward in path.pieces)


def to_path_set(
    graph: GroundingGraph,
    paths: list[Any],
    depth: int,
    *,
    with_goals: bool = False,
    groups: list[int] | None = None,
    route: Any = None,
) -> PathSet:
    """ "stay" plus ``paths`` as the robot's candidates, with ``depth`` pathlet slots.

    ``with_goals`` adds the goal-directed variants of ``paths`` after them (``graph.goals``);
    ``groups`` (sizes of consecutive runs of ``paths``) makes them per run, the same
    variants as one set per run would have. ``route`` replaces the roadmap's route to a goal
    no path passes near (e.g. by one that remembers its answers).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> ps = to_path_set(g, roots(g), depth=4)
    >>> ps.labels[0], ps.depth, ps.states.shape[1] == g.paths("robot_path").states.shape[1]
    ('stay', 4, True)
    """
    evidence = graph.evidence
    config = graph.config
    goals = graph.goals if with_goals else ()
    return _candidates.prefixes_to_path_set(
        list(paths),
        evidence.history[-1],
        evidence.history,
        config.robot_speed,
        depth,
        config,
        goals=goals,
        segment_is_free=graph.world.roadmap.segment_is_free if goals else None,
        route=(route or graph.world.roadmap.route) if goals else None,
        groups=groups,
    )


def constructed(graph: GroundingGraph, depth: int) -> PathSet | None:
    """The graph's robot candidates that growing pathlets never produces, with ``depth`` slots.

    These (flagged ``retimed`` in the path set) carry timing a pathlet sequence has not: a
    trail keeps behind its person, a yield waits for one to pass. A search that grows its
    own paths scores them too, so it never lacks a plan enumeration would find.
    ``None`` when the graph has none.

    Examples
    --------
    >>> from factorgraph_nl.graph.grounding_graph import GroundingGraph
    >>> from factorgraph_nl.control import build_graph
    >>> from factorgraph_nl.testing import corridor_world, example_graph, sdc
    >>> walked = np.c_[np.linspace(3.0, 7.8, 7), np.ones(7)]  # a person walking east
    >>> g = build_graph([sdc("follow", None, "the person")], corridor_world(),
    ...     history=np.c_[np.full(7, 1.5), np.ones(7)], people={"person": walked})
    >>> constructed(g, depth=8).labels, constructed(g, depth=8).depth
    (('trail@person',), 8)
    >>> constructed(example_graph(), depth=8) is None  # its person has barely moved
    True
    """
    index = np.flatnonzero(graph.evidence.robot.retimed)
    if not len(index):
        return None
    return graph.evidence.robot.select(index).with_depth(depth)


def with_robot_paths(graph: GroundingGraph, robot: PathSet) -> GroundingGraph:
    """``graph`` over other robot candidates, with exactly ``graph``'s variables and factors.

    ``with_candidates`` rebuilds the variables of the whole command; for a graph of some
    SDCs only (``graph.subgraph``) the same SDCs are selected again.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> first = example_graph().subgraph([0])
    >>> view = with_robot_paths(first, first.paths("robot_path"))
    >>> sorted(view.variables) == sorted(first.variables)
    True
    """
    view = graph.with_candidates(robot=robot)
    if set(view.variables) != set(graph.variables) or len(view.factors) != len(graph.factors):
        view = view.subgraph({f.sdc for f in graph.factors if f.sdc is not None})
    return view
