"""From a command and observations to a grounding graph: grounding, candidates, graph.

The one place the three steps meet. :func:`build_graph` grounds the command
(:func:`~factorgraph_nl.graph.grounded_command.ground_command`), generates the candidate
paths from the observations (:func:`~factorgraph_nl.candidates.command_paths.command_candidates`)
and joins them (:meth:`~factorgraph_nl.graph.grounding_graph.GroundingGraph.from_structure`);
:func:`with_observations` keeps the grounded command and replaces the observations, which
gives exactly what rebuilding would.
"""

from __future__ import annotations

from types import MappingProxyType
from typing import Any

from factorgraph_nl.candidates.command_paths import command_candidates
from factorgraph_nl.errors import GraphError
from factorgraph_nl.graph.evidence import Evidence, history_array
from factorgraph_nl.graph.grounded_command import GraphStructure, check_observed, ground_command
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.graph.structure import normalise_people
from factorgraph_nl.world.path_config import CandidateConfig

__all__ = ["build_graph", "observe", "with_observations"]


def observe(structure: GraphStructure, history: Any, people: Any) -> Evidence:
    """The evidence of ``structure`` for these observations: checked, with its candidates.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> s = ground_command([sdc("go", "to", "kitchen")], corridor_world(),
    ...     config=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))
    >>> e = observe(s, [2.0, 1.0], None)
    >>> e.history.tolist(), e.robot.labels[0]
    ([[2.0, 1.0]], 'stay')
    """
    config, world = structure.config, structure.world
    if world is None or getattr(world, "roadmap", None) is None:
        raise GraphError("candidate paths need a world with a roadmap", fix="pass a World")
    history = history_array(history, world, config.history_steps_kept)
    observed = normalise_people(people)  # kept as they are when normalised already
    check_observed(structure, observed)
    found = command_candidates(structure, history, observed)
    return Evidence(
        history,
        MappingProxyType(dict(observed)),
        found.robot,
        MappingProxyType(dict(found.people)),
        found.goals,
        MappingProxyType(dict(found.person_couplings)),
        MappingProxyType(dict(found.trail_couplings)),
        MappingProxyType(dict(found.personal_spaces)),
        MappingProxyType(dict(found.routes)),
    )


def build_graph(
    sdcs: Any,
    world: Any,
    *,
    history: Any = None,
    people: Any = None,
    candidates: CandidateConfig | None = None,
    command: str = "",
) -> GroundingGraph:
    """The grounding graph of ``sdcs`` (a list of SDC or a ParseResult) in ``world``.

    Parameters
    ----------
    history : (T, 2) array, (x, y), object with ``.xy``, or None
        The robot's positions so far at ``candidates.dt``; the last is the current
        one. None: the roadmap node nearest the middle of the map.
    people : {name: (T, 2) array or PersonObservation} or list, optional
        The people the robot sees, observed at the same ``dt`` up to now.
    candidates : CandidateConfig
        How candidate paths and landmark domains are generated.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> world = corridor_world()
    >>> sdcs = [sdc("follow", None, "the person"), sdc("go", "to", "kitchen")]
    >>> g = build_graph(sdcs, world, history=[2.0, 1.0], people={"person": [[6.0, 1.0]]},
    ...     candidates=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))
    >>> sorted(g.variables)[:4]
    ['figure[0]', 'figure[1]', 'landmark[0]', 'landmark[1]']
    >>> [f.name for f in g.factors if f.sdc == 1]
    ['sdc1.figure', 'sdc1.verb', 'sdc1.relation', 'sdc1.landmark']
    """
    observed = normalise_people(people)
    structure = ground_command(
        sdcs, world, people=observed, config=candidates or CandidateConfig(), command=command
    )
    return GroundingGraph.from_structure(structure, observe(structure, history, observed))


def with_observations(
    graph: GroundingGraph, *, history: Any = None, people: Any = None
) -> GroundingGraph:
    """``graph``'s grounded command over new observations: exactly what rebuilding gives.

    ``people`` must observe (at least) the people the graph refers to; omitted arguments
    keep the graph's current observations.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> config = CandidateConfig(depth=2, max_paths=20, horizon_seconds=8)
    >>> g = build_graph([sdc("go", "to", "kitchen")], corridor_world(), history=[2.0, 1.0],
    ...                 candidates=config)
    >>> moved = with_observations(g, history=[[2.0, 1.0], [3.0, 1.0]])
    >>> [f.name for f in moved.factors] == [f.name for f in g.factors]
    True
    >>> moved.evidence.history[-1].tolist()
    [3.0, 1.0]
    """
    evidence = graph.evidence
    history = evidence.history if history is None else history
    observed = normalise_people(people) if people is not None else evidence.people
    return graph.with_evidence(observe(graph.structure, history, observed))
