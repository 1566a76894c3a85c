"""The grounding factor graph: one object every inference backend and the controller share.

Each SDC becomes explicit figure, verb, relation and landmark factors (Eq. 4) bound to
state variables (the robot's and people's state sequences) and correspondence variables
Φ (which entity grounds each figure and landmark, which piece of the path grounds each
relation), plus the prior p(s_1..s_T) (Eq. 3). Every factor scores in log space; the cost
of an assignment is minus the sum of the factors' log-potentials (Eq. 2), summed exactly
(``math.fsum``) so the order of the factors never changes it.

The structure is fixed per command (:mod:`factorgraph_nl.graph.grounded_command`). The
evidence — the robot's history H, the people's observed positions and the candidate paths,
given as data — is replaced with :meth:`GroundingGraph.with_evidence`; the graph never
generates candidates itself (:func:`factorgraph_nl.control.build_graph` composes the steps).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from types import MappingProxyType
from typing import Any

import numpy as np

from factorgraph_nl.errors import GraphError
from factorgraph_nl.graph.evidence import Evidence
from factorgraph_nl.graph.factors import Factor
from factorgraph_nl.graph.grounded_command import GraphStructure, sdc_names
from factorgraph_nl.graph.scoring import GraphScoring
from factorgraph_nl.graph.variables import Variable, person_path, segment_labels
from factorgraph_nl.sdc import SDC
from factorgraph_nl.world.entities import Entity
from factorgraph_nl.world.path_config import CandidateConfig
from factorgraph_nl.world.paths import PathSet

__all__ = ["Evidence", "GroundingGraph"]


class GroundingGraph(GraphScoring):
    """Variables, factors and evidence of one planning step.

    Build one from a command with :meth:`build`; :meth:`__init__` takes explicit
    variables and factors (random test graphs, hand-made examples).

    Examples
    --------
    >>> from factorgraph_nl.graph.factors import TableFactor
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
        grounding: GraphStructure | None = None,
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
    def from_structure(cls, structure: GraphStructure, evidence: Evidence) -> GroundingGraph:
        """The graph of a grounded command over the candidate paths in ``evidence``.

        The candidates come as data: :func:`factorgraph_nl.control.build_graph` composes
        grounding, candidate generation and this call.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> again = GroundingGraph.from_structure(g.structure, g.evidence)
        >>> sorted(again.variables) == sorted(g.variables)
        True
        """
        return cls._assemble(structure, structure.factors, evidence, {})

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
        title = grounding.command or sdc_names(grounding.sdcs)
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

    def with_evidence(self, evidence: Evidence) -> GroundingGraph:
        """The same structure over new evidence (new observations and their candidates).

        Tables that depend on the phrases only (figure, landmark) are kept.
        :func:`factorgraph_nl.control.with_observations` makes the evidence from new
        observations.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> moved = g.with_evidence(g.evidence.with_paths(robot=g.evidence.robot.select([0])))
        >>> [f.name for f in moved.factors] == [f.name for f in g.factors]
        True
        >>> moved.variables["robot_path"].labels
        ('stay',)
        """
        grounding, _ = self._require_grounding()
        return self._assemble(grounding, self._factors, evidence, self._evidence_free_cache())

    def with_candidates(
        self, robot: PathSet | None = None, people: Mapping[str, PathSet] | None = None
    ) -> GroundingGraph:
        """The same structure over other candidate paths (a backend's own path sets).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> mine = PathSet.from_states(g.evidence.history, np.full((1, 8, 2), [9.0, 1.0]),
        ...                            dt=1.0, depth=g.evidence.robot.depth)
        >>> g.with_candidates(robot=mine).variables["robot_path"].labels
        ('path 0',)
        """
        grounding, evidence = self._require_grounding()
        new = evidence.with_paths(robot=robot, people=people)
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
        ['sdc0.figure', 'sdc0.verb', 'sdc0.landmark', 'clearance.robot_path',
         'prior.robot_path', 'prior.person_path[person]']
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

    def _require_grounding(self) -> tuple[GraphStructure, Evidence]:
        if self._grounding is None or self._evidence is None:
            raise GraphError(
                "this graph was not built from a command",
                fix="use factorgraph_nl.control.build_graph(...)",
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
        """The goal points of the robot's goal-directed candidates
        (:mod:`factorgraph_nl.candidates.goals`).

        Backends that grow paths of their own add the same goal variants to them.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> sorted(g.label for g in example_graph().goals)
        ['kitchen', 'kitchen|in', 'person']
        """
        return list(self._require_grounding()[1].goals)

    @property
    def structure(self) -> GraphStructure:
        """The grounded command: SDCs, world, entities, domains of Φ, factors.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().structure.people_used
        ('person',)
        """
        return self._require_grounding()[0]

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
        10
        """
        from factorgraph_nl.graph.pgmpy_export import to_pgmpy

        return to_pgmpy(self)

    def to_spec(self) -> Any:
        """The plain :class:`factorgraph_nl.graph.spec.GraphSpec` a renderer draws.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().to_spec().sdc_words(1)
        '(you) go to the kitchen'
        """
        from factorgraph_nl.graph.spec_from_graph import to_spec

        return to_spec(self)
