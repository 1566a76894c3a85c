"""The grounding factor graph: one object every inference backend and the controller share.

Each SDC becomes explicit figure, verb, relation and landmark factors (Eq. 4) bound to
state variables (the robot's and people's state sequences) and correspondence variables
Φ (which entity grounds each figure and landmark, which piece of the path grounds each
relation), plus the prior p(s_1..s_T) (Eq. 3). Every factor scores in log space; the cost
of an assignment is minus the sum of the factors' log-potentials (Eq. 2), summed exactly
(``math.fsum``) so the order of the factors never changes it.

The structure is fixed per command. The evidence — the robot's history H and the
people's observed positions — is replaced with :meth:`GroundingGraph.with_evidence`,
which gives exactly what rebuilding would.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from factorgraph_nl.candidates import CandidateConfig, person_candidates, robot_candidates
from factorgraph_nl.comes_along import (
    COMES_ALONG,
    collects_landmark,
    evades_landmark,
    follows_robot,
    most_likely,
    with_comes_along,
)
from factorgraph_nl.entities import Entity, PersonObservation
from factorgraph_nl.errors import GraphError
from factorgraph_nl.factors import Factor
from factorgraph_nl.grounding import (
    _verb_name,
    normalise_people,
    plan_structure,
    world_entities,
)
from factorgraph_nl.paths import PathSet
from factorgraph_nl.plan import Plan
from factorgraph_nl.pursuit import PURSUES, approaches_robot
from factorgraph_nl.sdc import SDC
from factorgraph_nl.trail import FOLLOWING_VERBS, trail_candidate
from factorgraph_nl.variables import Variable, person_path, segment_labels

__all__ = ["Evidence", "GroundingGraph"]


@dataclass(frozen=True, eq=False)
class Evidence:
    """What the graph observed: the robot's history and people, and the candidate paths.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> e = example_graph().evidence
    >>> e.history.tolist(), sorted(e.people), len(e.robot), sorted(e.person_paths)
    ([[2.0, 1.0]], ['person'], 13, ['person'])
    """

    history: np.ndarray  # (H, 2), the last row is the robot's current position
    people: Mapping[str, PersonObservation]
    robot: PathSet
    person_paths: Mapping[str, PathSet]


@dataclass(frozen=True, eq=False)
class _Grounding:
    sdcs: tuple[SDC, ...]
    world: Any
    config: CandidateConfig
    entities: Mapping[str, Entity]
    domains: Mapping[str, tuple[str, ...]]
    people_used: tuple[str, ...]
    warnings: tuple[str, ...] = field(default=())
    command: str = ""


def _landmark_people(grounding: _Grounding, verb_test: Any = collects_landmark) -> list[str]:
    """People in the landmark domain of a verb that passes ``verb_test``: by default the
    collecting verbs (bring), whose people may come along."""
    found = []
    for k, sdc in enumerate(grounding.sdcs):
        if not verb_test(_verb_name(sdc)):
            continue
        for label in grounding.domains.get(f"landmark[{k}]", ()):
            entity = grounding.entities[label]
            if entity.kind == "person" and entity.name in grounding.people_used:
                found.append(entity.name)
    return list(dict.fromkeys(found))


def _follows(verb: str | None) -> bool:
    from factorgraph_nl.models.registry import in_families

    return in_families("verb", verb, FOLLOWING_VERBS)


def _with_trails(robot: PathSet, grounding, tracks, person_paths, config, world) -> PathSet:
    """The robot's candidates plus a trail candidate per person a follow clause follows."""
    for name in _landmark_people(grounding, _follows):
        paths = person_paths[name]
        best = most_likely(paths, speed=config.person_speed, log_free=_log_free(paths, world))
        trail = trail_candidate(
            robot.states[0, : robot.history_steps],
            tracks[name],
            paths.future[best],
            name=name,
            dt=config.dt,
            robot_speed=config.robot_speed,
            future_steps=config.future_steps,
            depth=robot.pathlets.shape[1],
            segment_points=config.segment_points,
            segment_is_free=world.roadmap.segment_is_free,
            route=getattr(world.roadmap, "route", None),
        )
        if trail is not None and trail.labels[0] not in robot.labels:
            robot = robot.concat(trail)
    return robot


def _robot_goals(grounding: _Grounding, observed: Mapping, here: Any = None) -> list:
    """Goal points of every entity a landmark may ground to (goal-directed candidates)."""
    from factorgraph_nl.goals import landmark_goals

    labels = [
        label
        for k in range(len(grounding.sdcs))
        for label in grounding.domains.get(f"landmark[{k}]", ())
    ]
    unique = list(dict.fromkeys(labels))
    return landmark_goals(grounding.entities, unique, grounding.world, observed, here)


def _log_free(paths: PathSet, world: Any) -> np.ndarray:
    """The person prior's occupancy term of each candidate (0 free, -inf through a wall)."""
    from factorgraph_nl.factors import _not_occupied, _occupancy_by_step

    is_free = _not_occupied(world.map)
    future = paths.states[:, paths.history_steps - 1 :]
    return _occupancy_by_step(future, is_free, world.map.resolution)


def _history_array(history: Any, world: Any, keep: int | None) -> np.ndarray:
    if history is None:
        if world is None:
            raise GraphError("the robot's position is needed", fix="pass history=(x, y)")
        xmin, xmax, ymin, ymax = world.map.extent()
        centre = np.array([(xmin + xmax) / 2, (ymin + ymax) / 2])
        history = world.roadmap.node_xy(world.roadmap.nearest_node(centre))
    for attribute in ("xy", "states", "positions"):
        if hasattr(history, attribute) and not isinstance(history, np.ndarray):
            history = getattr(history, attribute)
    try:
        array = np.asarray(history, dtype=float)
    except (TypeError, ValueError):
        raise GraphError(
            "history must be (T, 2) finite positions", value=history, fix="pass (x, y) rows"
        ) from None
    array = array.reshape(1, 2) if array.shape == (2,) else array
    if array.ndim != 2 or array.shape[1] != 2 or not len(array) or not np.isfinite(array).all():
        raise GraphError(
            "history must be (T, 2) finite positions", value=array.shape, fix="pass (x, y) rows"
        )
    if world is not None and not world.map.in_bounds(array[-1]):
        xmin, xmax, ymin, ymax = world.map.extent()
        raise GraphError(
            "the robot's position is off the map",
            value=array[-1].round(2).tolist(),
            fix=f"use x in [{xmin:.1f}, {xmax:.1f}] and y in [{ymin:.1f}, {ymax:.1f}]",
        )
    return array if keep is None else array[-keep:]


def _align(observed: np.ndarray, steps: int) -> np.ndarray:
    # People are observed at the graph's dt and up to now: keep the last `steps`, padding
    # the front with the first observation.
    if len(observed) >= steps:
        return observed[-steps:]
    pad = np.repeat(observed[:1], steps - len(observed), axis=0)
    return np.concatenate([pad, observed])


class GroundingGraph:
    """Variables, factors and evidence of one planning step.

    Build one from a command with :meth:`build`; :meth:`__init__` takes explicit
    variables and factors (random test graphs, hand-made examples).

    Examples
    --------
    >>> from factorgraph_nl.factors import TableFactor
    >>> x = Variable("x", "state", ("a", "b"))
    >>> f = TableFactor("f", "prior", None, ("x",), table=np.log([0.5, 0.25]))
    >>> g = GroundingGraph([x], [f])
    >>> round(g.cost({"x": "b"}), 4), g.factor_costs({"x": 0})
    (1.3863, {'f': 0.6931471805599453})
    """

    def __init__(
        self,
        variables: Iterable[Variable] | Mapping[str, Variable],
        factors: Sequence[Factor],
        *,
        title: str = "",
        grounding: _Grounding | None = None,
        evidence: Evidence | None = None,
        cache: Mapping[str, np.ndarray] | None = None,
    ) -> None:
        if isinstance(variables, Mapping):
            variables = variables.values()
        table = {v.name: v for v in variables}
        self._variables = MappingProxyType(table)
        self._factors = tuple(factors)
        names = [f.name for f in self._factors]
        if len(set(names)) != len(names):
            raise GraphError("factor names must be unique", value=names)
        for factor in self._factors:
            missing = [v for v in factor.variables if v not in table]
            if missing:
                raise GraphError(
                    f"factor {factor.name} touches unknown variables",
                    value=missing,
                    choices=list(table),
                )
        self.title = title
        self._grounding = grounding
        self._evidence = evidence
        self._cache: dict[str, np.ndarray] = dict(cache or {})
        # Work several factors of this graph share (distinct pieces, verb slots); it lives
        # and dies with the evidence, like the tables.
        self._scratch: dict[Any, Any] = {}

    # ----------------------------------------------------------------- building
    @classmethod
    def build(
        cls,
        sdcs: Any,
        world: Any,
        *,
        history: Any = None,
        people: Any = None,
        candidates: CandidateConfig | None = None,
        command: str = "",
    ) -> GroundingGraph:
        """The graph of ``sdcs`` (a list of SDC or a ParseResult) in ``world``.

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
        >>> g = GroundingGraph.build(sdcs, world, history=[2.0, 1.0],
        ...     people={"person": [[6.0, 1.0]]},
        ...     candidates=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))
        >>> sorted(g.variables)[:4]
        ['figure[0]', 'figure[1]', 'landmark[0]', 'landmark[1]']
        >>> [f.name for f in g.factors if f.sdc == 1]
        ['sdc1.figure', 'sdc1.verb', 'sdc1.relation', 'sdc1.landmark']
        """
        if isinstance(sdcs, str):
            raise GraphError(
                "build takes SDCs, not the command's text",
                value=sdcs,
                fix="pass parse_command(text) (factorgraph_nl.language) or a list of SDC",
            )
        if hasattr(sdcs, "sdcs"):
            command = command or getattr(sdcs, "command", "")
            sdcs = sdcs.sdcs
        sdcs = tuple(sdcs)
        config = candidates or CandidateConfig()
        observed = normalise_people(people)
        entities: dict[str, Entity] = {"you": Entity("you", "robot", "you")}
        found = [
            Entity(p.name, "person", p.name, p.aliases, speaker=p.speaker)
            for p in observed.values()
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
        structure = plan_structure(sdcs, entities, config)
        grounding = _Grounding(
            sdcs,
            world,
            config,
            MappingProxyType(entities),
            MappingProxyType(dict(structure.domains)),
            tuple(structure.people_used),
            tuple(structure.warnings),
            command,
        )
        evidence = cls._make_evidence(grounding, history, observed)
        return cls._assemble(grounding, structure.factors, evidence, {})

    @staticmethod
    def _make_evidence(grounding: _Grounding, history: Any, observed: Mapping) -> Evidence:
        config, world = grounding.config, grounding.world
        if world is None or getattr(world, "roadmap", None) is None:
            raise GraphError("candidate paths need a world with a roadmap", fix="pass a World")
        history = _history_array(history, world, config.history_steps_kept)
        missing = [p for p in grounding.people_used if p not in observed]
        if missing:
            raise GraphError(
                "no observation of",
                value=missing,
                choices=list(observed),
                fix="pass every person the graph was built with",
            )
        robot = robot_candidates(
            world.roadmap, history, config, goals=_robot_goals(grounding, observed, history[-1])
        )
        person_paths = {
            name: person_candidates(
                world.roadmap, _align(observed[name].observed, len(history)), config
            )
            for name in grounding.people_used
        }
        tracks = {name: _align(observed[name].observed, len(history)) for name in person_paths}
        following = [n for n in tracks if follows_robot(history, tracks[n], dt=config.dt)]
        # Someone the robot keeps away from who walks at it, or after it, is a pursuer:
        # that future comes first (a chaser does not wait to be "collected").
        pursuing = [
            name
            for name in _landmark_people(grounding, evades_landmark)
            if name in following or approaches_robot(history, tracks[name], dt=config.dt)
        ]
        for label, names in (
            (PURSUES, pursuing),
            (COMES_ALONG, [*_landmark_people(grounding), *following]),
        ):
            for name in dict.fromkeys(names):
                person_paths[name] = with_comes_along(  # kept if it has one already
                    person_paths[name],
                    speed=config.person_speed,
                    log_free=_log_free(person_paths[name], world),
                    label=label,
                )
        robot = _with_trails(robot, grounding, tracks, person_paths, config, world)
        return Evidence(
            history, MappingProxyType(dict(observed)), robot, MappingProxyType(person_paths)
        )

    @classmethod
    def _assemble(cls, grounding, factors, evidence: Evidence, cache) -> GroundingGraph:
        variables = [Variable("robot_path", "state", evidence.robot.labels)]
        for name in grounding.people_used:
            variables.append(
                Variable(person_path(name), "state", evidence.person_paths[name].labels)
            )
        segments = segment_labels(evidence.robot.depth)
        for k in range(len(grounding.sdcs)):
            for role in ("figure", "landmark"):
                name = f"{role}[{k}]"
                if name in grounding.domains:
                    variables.append(Variable(name, "correspondence", grounding.domains[name]))
            if any(f.name == f"sdc{k}.relation" for f in factors):
                variables.append(Variable(f"segment[{k}]", "correspondence", segments))
        title = grounding.command or " / ".join(
            " ".join(str(v) for v in s.to_json().values() if v) for s in grounding.sdcs
        )
        return cls(
            variables, factors, title=title, grounding=grounding, evidence=evidence, cache=cache
        )

    def _evidence_free_cache(self) -> dict[str, np.ndarray]:
        # Figure and landmark tables depend on phrases and entities only.
        return {
            f.name: self._cache[f.name]
            for f in self._factors
            if f.name in self._cache
            and all(self._variables[v].kind == "correspondence" for v in f.variables)
        }

    def with_evidence(self, *, history: Any = None, people: Any = None) -> GroundingGraph:
        """The same structure with new evidence: exactly what :meth:`build` would give.

        ``people`` must observe (at least) the people this graph refers to; omitted
        arguments keep the current evidence.

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world, sdc
        >>> config = CandidateConfig(depth=2, max_paths=20, horizon_seconds=8)
        >>> g = GroundingGraph.build([sdc("go", "to", "kitchen")], corridor_world(),
        ...                          history=[2.0, 1.0], candidates=config)
        >>> moved = g.with_evidence(history=[[2.0, 1.0], [3.0, 1.0]])
        >>> [f.name for f in moved.factors] == [f.name for f in g.factors]
        True
        >>> moved.evidence.history[-1].tolist()
        [3.0, 1.0]
        """
        grounding, evidence = self._require_grounding()
        if history is None:
            history = evidence.history
        observed = normalise_people(people) if people is not None else evidence.people
        new = self._make_evidence(grounding, history, observed)
        return self._assemble(grounding, self._factors, new, self._evidence_free_cache())

    def with_candidates(
        self, robot: PathSet | None = None, people: Mapping[str, PathSet] | None = None
    ) -> GroundingGraph:
        """The same structure over other candidate paths (a backend's own path sets).

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world, sdc
        >>> g = GroundingGraph.build([sdc("go", "to", "kitchen")], corridor_world(),
        ...     history=[2.0, 1.0], candidates=CandidateConfig(max_paths=20, horizon_seconds=8))
        >>> mine = PathSet.from_states(g.evidence.history, np.full((1, 8, 2), [9.0, 1.0]),
        ...                            dt=1.0, depth=g.evidence.robot.depth)
        >>> g.with_candidates(robot=mine).variables["robot_path"].labels
        ('path 0',)
        """
        grounding, evidence = self._require_grounding()
        person_paths = dict(evidence.person_paths)
        person_paths.update(people or {})
        new = Evidence(
            evidence.history,
            evidence.people,
            robot or evidence.robot,
            MappingProxyType(person_paths),
        )
        return self._assemble(grounding, self._factors, new, self._evidence_free_cache())

    def subgraph(self, sdcs: Iterable[int]) -> GroundingGraph:
        """The graph of some SDCs only (Alg. 2 ranks plans by SDC_1..SDC_c), same evidence.

        Keeps those SDCs' factors, the robot's prior and the prior of every person a kept
        factor still touches; shares the cached tables, so it costs nothing to make.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> first = example_graph().subgraph([0])
        >>> [f.name for f in first.factors]  # doctest: +NORMALIZE_WHITESPACE
        ['sdc0.figure', 'sdc0.verb', 'sdc0.landmark', 'prior.robot_path',
         'prior.person_path[person]']
        """
        keep = set(sdcs)
        factors = [f for f in self._factors if f.sdc in keep]
        touched = {v for f in factors for v in f.variables} | {"robot_path"}
        factors += [f for f in self._factors if f.sdc is None and set(f.variables) <= touched]
        variables = [v for name, v in self._variables.items() if name in touched]
        graph = GroundingGraph(
            variables, factors, title=self.title, grounding=self._grounding, evidence=self._evidence
        )
        graph._cache = self._cache  # same evidence, same tables
        graph._scratch = self._scratch
        return graph

    def _require_grounding(self) -> tuple[_Grounding, Evidence]:
        if self._grounding is None or self._evidence is None:
            raise GraphError(
                "this graph was not built from a command", fix="use GroundingGraph.build(...)"
            )
        return self._grounding, self._evidence

    # ----------------------------------------------------------------- access
    @property
    def variables(self) -> Mapping[str, Variable]:
        """Variables by name (read-only).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().variables["landmark[1]"]
        Variable(name='landmark[1]', kind='correspondence', labels=('kitchen',))
        """
        return self._variables

    @property
    def factors(self) -> tuple[Factor, ...]:
        """Factors, per SDC (figure, verb, relation, landmark), then the priors.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> [f.name for f in example_graph().factors][-2:]
        ['prior.robot_path', 'prior.person_path[person]']
        """
        return self._factors

    @property
    def evidence(self) -> Evidence:
        """The history, people and candidate paths (GraphError for hand-made graphs).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().evidence.robot.labels[0]
        'stay'
        """
        return self._require_grounding()[1]

    @property
    def goals(self) -> list:
        """The goal points of the robot's goal-directed candidates (:mod:`factorgraph_nl.goals`).

        Backends that grow paths of their own add the same goal variants to them.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> sorted(g.label for g in example_graph().goals)
        ['kitchen', 'kitchen|in', 'person']
        """
        grounding, evidence = self._require_grounding()
        # Beam search asks at every level: work out the goals once per evidence (a subgraph
        # shares this scratch, so the key names the landmark domains they come from).
        key = ("goals", tuple(sorted(grounding.domains.items())))
        if key not in self._scratch:
            self._scratch[key] = _robot_goals(grounding, evidence.people, evidence.history[-1])
        return self._scratch[key]

    @property
    def sdcs(self) -> tuple[SDC, ...]:
        """The SDCs the graph grounds (empty for hand-made graphs).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> [s.verb_name for s in example_graph().sdcs]
        ['follow', 'go']
        """
        return self._grounding.sdcs if self._grounding else ()

    @property
    def world(self) -> Any:
        """The world the graph is grounded in (None for hand-made graphs).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().world.name
        'corridor'
        """
        return self._grounding.world if self._grounding else None

    @property
    def config(self) -> CandidateConfig:
        """The candidate configuration the graph was built with.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().config.max_paths
        12
        """
        return self._grounding.config if self._grounding else CandidateConfig()

    @property
    def entities(self) -> Mapping[str, Entity]:
        """Every entity a phrase may ground to, by label (with its kind).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> [(e.label, e.kind) for e in example_graph().entities.values()][:3]
        [('you', 'robot'), ('person', 'person'), ('office', 'place')]
        """
        return self._grounding.entities if self._grounding else MappingProxyType({})

    @property
    def warnings(self) -> tuple[str, ...]:
        """User-visible grounding warnings (phrases that matched nothing).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().warnings
        ()
        """
        return self._grounding.warnings if self._grounding else ()

    @property
    def family_context(self) -> dict[str, Any]:
        """The keyword context offered to factor families.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> sorted(example_graph().family_context)
        ['dt', 'history_steps', 'visibility', 'world']
        """
        robot = self._evidence.robot if self._evidence else None
        world = self.world
        return {
            "dt": robot.dt if robot is not None else self.config.dt,
            "history_steps": robot.history_steps if robot is not None else 1,
            "world": world,
            "visibility": getattr(world, "visibility", None),
        }

    def paths(self, variable: str) -> PathSet:
        """The candidate paths behind a state variable.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().paths("person_path[person]").states.shape
        (3, 16, 2)
        """
        evidence = self.evidence
        if variable == "robot_path":
            return evidence.robot
        for name, paths in evidence.person_paths.items():
            if variable == person_path(name):
                return paths
        raise GraphError(
            "not a state variable",
            value=variable,
            choices=[v.name for v in self._variables.values() if v.kind == "state"],
        )

    def state_variable_of(self, entity: Entity) -> str | None:
        """The state variable of a moving entity (None for places and objects).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.state_variable_of(g.entities["person"]), g.state_variable_of(g.entities["kitchen"])
        ('person_path[person]', None)
        """
        if entity.kind == "robot":
            return "robot_path"
        if entity.kind == "person":
            return person_path(entity.name)
        return None

    def domain_entities(self, variable: str) -> list[Entity]:
        """The entities a correspondence variable ranges over, in label order.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> [e.kind for e in example_graph().domain_entities("landmark[0]")]
        ['person']
        """
        return [self.entities[label] for label in self._variables[variable].labels]

    def factors_of(self, variable: str) -> tuple[Factor, ...]:
        """The factors that touch ``variable``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> [f.name for f in example_graph().factors_of("segment[1]")]
        ['sdc1.relation']
        """
        return tuple(f for f in self._factors if variable in f.variables)

    # ----------------------------------------------------------------- tables and costs
    def log_table(self, factor: Factor) -> np.ndarray:
        """The factor's log-potential table, computed once per evidence and cached.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.log_table(g.factors[1]).shape  # figure, landmark, robot_path, person_path
        (1, 1, 13, 3)
        """
        table = self._cache.get(factor.name)
        if table is None:
            table = np.array(factor.compute(self), dtype=float)
            shape = tuple(self._variables[v].size for v in factor.variables)
            if table.shape != shape:
                raise GraphError(
                    f"factor {factor.name} table has the wrong shape",
                    value=table.shape,
                    fix=f"return an array of shape {shape}",
                )
            if np.isnan(table).any() or np.isposinf(table).any():
                raise GraphError(
                    f"factor {factor.name} returned NaN or +inf log-scores",
                    fix="return finite log-scores, or -inf where impossible",
                )
            table.setflags(write=False)
            self._cache[factor.name] = table
        return table

    def tables(self) -> dict[str, np.ndarray]:
        """Every factor's table, by factor name (computes all of them).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> len(example_graph().tables())
        9
        """
        return {f.name: self.log_table(f) for f in self._factors}

    def index(self, assignment: Mapping[str, int | str]) -> dict[str, int]:
        """An assignment of every variable as indices (labels are looked up).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.index({**{v: 0 for v in g.variables}, "segment[1]": "whole"})["segment[1]"]
        3
        """
        missing = [v for v in self._variables if v not in assignment]
        if missing:
            raise GraphError("assignment misses variables", value=missing)
        out = {}
        for name, value in assignment.items():
            if name not in self._variables:
                raise GraphError("unknown variable", value=name, choices=list(self._variables))
            variable = self._variables[name]
            if isinstance(value, str):
                out[name] = variable.index(value)
            elif 0 <= int(value) < variable.size:
                out[name] = int(value)
            else:
                raise GraphError(f"index out of range for {name}", value=value)
        return out

    def factor_costs(self, assignment: Mapping[str, int | str]) -> dict[str, float]:
        """Each factor's cost (minus its log-potential) under ``assignment``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.factor_costs({v: 0 for v in g.variables})["sdc0.figure"]
        0.0
        """
        index = self.index(assignment)
        return {
            f.name: 0.0 - float(self.log_table(f)[tuple(index[v] for v in f.variables)])
            for f in self._factors
        }

    def cost(self, assignment: Mapping[str, int | str]) -> float:
        """The total cost: ``math.fsum`` of the factor costs (exact, order-free).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> a = {v: 0 for v in g.variables}
        >>> g.cost(a) == math.fsum(g.factor_costs(a).values())
        True
        """
        return math.fsum(self.factor_costs(assignment).values())

    def plan(self, assignment: Mapping[str, int | str], *, backend: str = "") -> Plan:
        """The :class:`Plan` of a full assignment (what every backend returns).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.plan({v: 0 for v in g.variables}).assignment["robot_path"]
        'stay'
        """
        return Plan.from_graph(self, self.index(assignment), backend=backend)

    def best_plan_exhaustive(self, max_entries: int = 10**7) -> Plan:
        """The exact optimum by brute force (small graphs; see ``testing.exhaustive_argmin``).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().best_plan_exhaustive().assignment["landmark[1]"]
        'kitchen'
        """
        from factorgraph_nl.testing import exhaustive_argmin

        return exhaustive_argmin(self, max_entries=max_entries)

    # ----------------------------------------------------------------- views
    def summary(self) -> str:
        """Variables with their domain sizes, and factors with the variables they touch.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> print(example_graph().summary().splitlines()[0])
        GroundingGraph: Follow the person, then go to the kitchen.
        """
        lines = [f"GroundingGraph: {self.title}" if self.title else "GroundingGraph"]
        lines.append(f"  {len(self._variables)} variables:")
        for v in self._variables.values():
            lines.append(f"    {v.name:<24} {v.kind:<15} {v.size} labels")
        lines.append(f"  {len(self._factors)} factors:")
        for f in self._factors:
            lines.append(f"    {f.name:<24} {f.label:<28} ({', '.join(f.variables)})")
        lines.extend(f"  warning: {w}" for w in self.warnings)
        return "\n".join(lines)

    def __repr__(self) -> str:
        sizes = ", ".join(f"{v.name}:{v.size}" for v in self._variables.values())
        return f"<GroundingGraph {len(self._factors)} factors; {sizes}>"

    def to_pgmpy(self) -> Any:
        """A pgmpy DiscreteMarkovNetwork over this graph's variables (imported lazily).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> len(example_graph().to_pgmpy().get_factors())
        9
        """
        from factorgraph_nl.pgmpy_export import to_pgmpy

        return to_pgmpy(self)

    def to_spec(self) -> Any:
        """The plain :class:`factorgraph_nl.spec.GraphSpec` a renderer draws.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().to_spec().sdc_words(1)
        '(you) go to the kitchen'
        """
        from factorgraph_nl.graph_spec import to_spec

        return to_spec(self)
