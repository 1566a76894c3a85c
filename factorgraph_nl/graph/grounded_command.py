"""A command grounded in a world: its entities, the domains of Φ, and its factors.

This is the part of a grounding graph that depends only on the command, the world and the
names of the people seen, never on where anyone is (:mod:`factorgraph_nl.graph.structure`).
The candidate generators (:mod:`factorgraph_nl.candidates`) read it to know whom each
clause is about; :meth:`GroundingGraph.from_structure` joins it with the evidence.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from factorgraph_nl.errors import GraphError
from factorgraph_nl.graph.events import EventVariable, event_variables
from factorgraph_nl.graph.factors import Factor
from factorgraph_nl.graph.structure import normalise_people, plan_structure, world_entities
from factorgraph_nl.sdc import SDC
from factorgraph_nl.world.entities import Entity
from factorgraph_nl.world.path_config import CandidateConfig

__all__ = ["GraphStructure", "check_observed", "ground_command", "sdc_names"]


@dataclass(frozen=True, eq=False)
class GraphStructure:
    """The command-dependent part of a grounding graph.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> s = ground_command([sdc("go", "to", "kitchen")], corridor_world())
    >>> s.domains["landmark[0]"], s.people_used, [f.name for f in s.factors][:2]
    (('kitchen',), (), ['sdc0.figure', 'sdc0.verb'])
    """

    sdcs: tuple[SDC, ...]
    world: Any
    config: CandidateConfig
    entities: Mapping[str, Entity]
    domains: Mapping[str, tuple[str, ...]]
    people_used: tuple[str, ...]
    warnings: tuple[str, ...] = field(default=())
    command: str = ""
    factors: tuple[Factor, ...] = field(default=())
    #: One event variable per clause condition (:mod:`factorgraph_nl.graph.events`).
    events: tuple[EventVariable, ...] = field(default=())

    def landmark_labels(self) -> list[str]:
        """Every entity label some landmark of the command may ground to, in order, once.

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world, sdc
        >>> ground_command([sdc("go", "to", "kitchen")], corridor_world()).landmark_labels()
        ['kitchen']
        """
        labels = [
            label for k in range(len(self.sdcs)) for label in self.domains.get(f"landmark[{k}]", ())
        ]
        return list(dict.fromkeys(labels))


def ground_command(
    sdcs: Any,
    world: Any,
    *,
    people: Any = None,
    config: CandidateConfig | None = None,
    command: str = "",
) -> GraphStructure:
    """Ground ``sdcs`` (a list of SDC or a ParseResult) in ``world`` and the people seen.

    Parameters
    ----------
    people : {name: (T, 2) array or PersonObservation} or list, optional
        The people the robot sees (only their names and aliases matter here).
    config : CandidateConfig
        The domain sizes (``max_landmarks``, ``landmark_margin``) and time step.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> s = ground_command([sdc("follow", None, "the person")], corridor_world(),
    ...                    people={"person": [[6.0, 1.0]]})
    >>> s.domains["landmark[0]"], s.people_used
    (('person',), ('person',))
    """
    if isinstance(sdcs, str):
        raise GraphError(
            "build_graph takes SDCs, not the command's text",
            value=sdcs,
            fix="pass parse_command(text) (factorgraph_nl.language) or a list of SDC",
        )
    if hasattr(sdcs, "sdcs"):
        command = command or getattr(sdcs, "command", "")
        sdcs = sdcs.sdcs
    sdcs = tuple(sdcs)
    config = config or CandidateConfig()
    observed = normalise_people(people)
    entities: dict[str, Entity] = {"you": Entity("you", "robot", "you")}
    # People no command can name (bystanders) are in the evidence, to keep clear of, but
    # never an entity a phrase grounds to.
    found = [
        Entity(p.name, "person", p.name, p.aliases, speaker=p.speaker)
        for p in observed.values()
        if not p.nameless
    ]
    for entity in found + world_entities(world):
        label = entity.label
        if label in entities:
            label = f"{entity.kind}:{label}"
        entities[label] = Entity(
            label,
            entity.kind,
            entity.name,
            entity.aliases,
            entity.class_name,
            entity.region,
            entity.speaker,
            entity.contents,
        )
    planned = plan_structure(sdcs, entities, config)
    return GraphStructure(
        sdcs,
        world,
        config,
        MappingProxyType(entities),
        MappingProxyType(dict(planned.domains)),
        tuple(planned.people_used),
        tuple(planned.warnings),
        command,
        tuple(planned.factors),
        event_variables(sdcs),
    )


def check_observed(structure: GraphStructure, observed: Mapping[str, Any]) -> None:
    """Refuse evidence that misses a person the structure refers to.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> s = ground_command([sdc("follow", None, "the person")], corridor_world(),
    ...                    people={"person": [[6.0, 1.0]]})
    >>> check_observed(s, {})
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.GraphError: no observation of ['person']; ...
    """
    missing = [p for p in structure.people_used if p not in observed]
    if missing:
        raise GraphError(
            "no observation of",
            value=missing,
            choices=list(observed),
            fix="pass every person the graph was built with",
        )


def sdc_names(sdcs: Sequence[SDC]) -> str:
    """A title made of the SDCs' words, for a graph built without the command's text.

    Examples
    --------
    >>> from factorgraph_nl.testing import sdc
    >>> sdc_names([sdc("go", "to", "kitchen")])
    'you go to kitchen'
    """
    return " / ".join(" ".join(str(v) for v in s.to_json().values() if v) for s in sdcs)
