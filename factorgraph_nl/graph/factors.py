"""The factors of a grounding graph (Eq. 3-4): figure, verb, relation, landmark and prior.

A factor is a small frozen record — its name, kind, SDC index, the variables it touches
and the family it uses — whose :meth:`Factor.log_table` gives one log-potential per joint
assignment of its variables (one axis per variable, in ``variables`` order; ``-inf``
where infeasible). The cost of an assignment is minus the sum of the factors' entries.
Tables are computed from the graph's path arrays and cached by the graph per evidence.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.graph.couplings import robot_dependent_column, trail_row
from factorgraph_nl.models.landmarks import score_entities
from factorgraph_nl.models.prior import (
    occupancy_by_step,
    person_path_log_prior,
    robot_path_log_prior,
)
from factorgraph_nl.models.registry import lookup
from factorgraph_nl.world.entities import Entity, Region
from factorgraph_nl.world.occupancy import not_occupied
from factorgraph_nl.world.paths import distinct_pieces, whole_pieces

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph

__all__ = [
    "FACTOR_KINDS",
    "Factor",
    "FigureFactor",
    "LandmarkFactor",
    "PriorFactor",
    "RelationFactor",
    "TableFactor",
    "VerbFactor",
]

FACTOR_KINDS: tuple[str, ...] = ("figure", "verb", "relation", "landmark", "prior")
#: Radius (m) of the region a person occupies when a relation uses them as a landmark.
PERSON_RADIUS = 0.5


@dataclass(frozen=True)
class Factor:
    """Base record of a factor; subclasses say how the table is computed.

    Examples
    --------
    >>> f = TableFactor("f", "prior", None, ("x",), table=np.log([0.5, 0.25]))
    >>> f.label, f.variables
    ('prior', ('x',))
    """

    name: str
    kind: str
    sdc: int | None
    variables: tuple[str, ...]
    family: str = ""
    phrase: str = ""

    @property
    def label(self) -> str:
        """How a picture names the factor: ``verb "follow"``, ``landmark "the kitchen"``.

        Examples
        --------
        >>> VerbFactor("sdc0.verb", "verb", 0, ("figure[0]",), "follow", "Follow").label
        'verb "Follow"'
        """
        words = self.phrase or self.family
        return f'{self.kind} "{words}"' if words else self.kind

    def log_table(self, graph: GroundingGraph) -> np.ndarray:
        """The (cached) log-potential table, one axis per variable in ``variables``.

        Examples
        --------
        >>> from factorgraph_nl.graph.grounding_graph import GroundingGraph
        >>> from factorgraph_nl.graph.variables import Variable
        >>> g = GroundingGraph([Variable("x", "state", ("a", "b"))],
        ...                    [TableFactor("f", "prior", None, ("x",), table=np.log([0.5, 0.25]))])
        >>> np.exp(g.factors[0].log_table(g)).tolist()
        [0.5, 0.25]
        """
        return graph.log_table(self)

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        """Compute the table afresh (the graph calls this; use :meth:`log_table`).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> np.array_equal(g.factors[1].compute(g), g.log_table(g.factors[1]))
        True
        """
        raise NotImplementedError


@dataclass(frozen=True, eq=False)
class TableFactor(Factor):
    """A factor with a given table (random test graphs, hand-made examples).

    Examples
    --------
    >>> TableFactor("f", "verb", 0, ("x", "y"), table=np.zeros((2, 3))).table.shape
    (2, 3)
    """

    table: np.ndarray = None  # type: ignore[assignment]

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        return np.asarray(self.table, dtype=float)


@dataclass(frozen=True)
class FigureFactor(Factor):
    """p(f_k | s_φk): how well the figure phrase (``query``; None if implicit) names each figure.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> g.factors[0].query, g.log_table(g.factors[0]).tolist()
    (None, [0.0])
    """

    query: str | None = None

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        entities = graph.domain_entities(self.variables[0])
        return score_entities("figure", self.query, entities, **graph.family_context)


@dataclass(frozen=True)
class LandmarkFactor(Factor):
    """p(l_k | s_φk): how well the landmark phrase names each candidate entity.

    ``query`` is the text matched: the phrase itself, or what a pronoun refers to.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> landmark = next(f for f in g.factors if f.name == "sdc1.landmark")
    >>> np.exp(g.log_table(landmark)).round(2).tolist()  # "the kitchen" ~ kitchen
    [0.9]
    """

    query: str = ""

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        entities = graph.domain_entities(self.variables[0])
        return score_entities("landmark", self.query, entities, **graph.family_context)


@dataclass(frozen=True)
class PriorFactor(Factor):
    """p(s_1..s_T) for one mover: ``family`` is "robot" or "person".

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> prior = next(f for f in g.factors if f.name == "prior.robot_path")
    >>> bool(np.isfinite(g.log_table(prior)).all())  # roadmap paths stay out of walls
    True
    """

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        paths = graph.paths(self.variables[0])
        config = graph.config
        world = graph.world
        is_free = not_occupied(world.map) if world is not None else None
        prior = robot_path_log_prior if self.family == "robot" else person_path_log_prior
        speed = config.robot_speed if self.family == "robot" else config.person_speed
        spacing = world.map.resolution if world is not None else 0.1
        steps = {"history_steps": paths.history_steps, "dt": paths.dt, "speed": speed}
        if self.family == "robot":  # its turns between pathlets, too (models/prior.py)
            pieces = (paths.segments, paths.segment_valid, paths.pathlets)
            score = prior(paths.states, pieces=pieces, **steps)
        else:
            score = prior(paths.states, **steps)
        if is_free is None:
            return score
        # The prior adds the occupancy term last; it is computed here once per distinct step.
        return score + occupancy_by_step(
            paths.states[:, paths.history_steps - 1 :], is_free, spacing
        )


def _place(sub: np.ndarray, sub_vars: tuple[str, ...], variables: tuple[str, ...], shape):
    """Broadcast ``sub`` (axes ``sub_vars``) over the axes ``variables`` of ``shape``."""
    order = [v for v in variables if v in sub_vars]
    sub = np.transpose(sub, [sub_vars.index(v) for v in order])
    expanded = sub.reshape([shape[i] if v in sub_vars else 1 for i, v in enumerate(variables)])
    return np.broadcast_to(expanded, shape)


@dataclass(frozen=True)
class VerbFactor(Factor):
    """p(v_k | s_φk): the verb family on the figure's and landmark's whole state sequences.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> g.factors[1].variables
    ('figure[0]', 'landmark[0]', 'robot_path', 'person_path[person]')
    """

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        family = lookup("verb", self.family)
        corr = [v for v in self.variables if graph.variables[v].kind == "correspondence"]
        states = tuple(v for v in self.variables if v not in corr)
        figure_var = corr[0]
        landmark_var = corr[1] if len(corr) > 1 else None
        shape = tuple(len(graph.variables[v].labels) for v in self.variables)
        table = np.full(shape, -np.inf)
        state_shape = shape[len(corr) :]
        landmarks = graph.domain_entities(landmark_var) if landmark_var else [None]
        for i, fig in enumerate(graph.domain_entities(figure_var)):
            for j, mark in enumerate(landmarks):
                sub, sub_vars = _verb_scores(graph, family, fig, mark)
                index = (i, j) if landmark_var else (i,)
                table[index] = _place(sub, sub_vars, states, state_shape)
        return table


def _motion(graph: GroundingGraph, entity: Entity) -> tuple[str | None, np.ndarray]:
    """The state variable of ``entity`` (or None if it is stationary) and its (N, T, 2) states."""
    variable = graph.state_variable_of(entity)
    if variable is not None:
        return variable, graph.paths(variable).states
    steps = graph.paths("robot_path").states.shape[1]
    return None, np.broadcast_to(entity.region.centroid, (1, steps, 2))


def _verb_scores(graph, family, figure: Entity, landmark: Entity | None):
    context = graph.family_context
    f_var, f_states = _motion(graph, figure)
    if landmark is None:
        return np.asarray(family(f_states, None, **context), float).reshape(-1), (f_var,)
    l_var, l_states = _motion(graph, landmark)
    if f_var is not None and l_var is not None and f_var != l_var:
        pairs, pair_vars = _verb_pairs(graph, family, f_var, f_states, l_var, l_states)
        return _with_robot_dependent(graph, family, pairs, pair_vars, f_states, l_states)
    return _verb_single(graph, family, f_var, f_states, l_var, l_states)


def _with_robot_dependent(graph, family, pairs, pair_vars, f_states, l_states):
    """Rescore the lines of a (robot, person) pair table whose states depend on the other side.

    A collected person's "comes along" column follows each robot row, so it is scored
    row-wise against ``robot_path``
    (:func:`~factorgraph_nl.graph.couplings.robot_dependent_column`);
    the robot's trail row follows each person column (:mod:`factorgraph_nl.candidates.trail`), so
    it is
    scored column-wise with the states that trail that continuation.
    """
    if "robot_path" not in pair_vars:
        return pairs, pair_vars
    robot_axis = pair_vars.index("robot_path")
    person_var = pair_vars[1 - robot_axis]
    along = robot_dependent_column(graph, person_var)
    if along is not None:
        column, person = along
        robot = (f_states, l_states)[robot_axis]
        pairs = _rescore_line(
            graph, family, pairs, robot_axis, 1 - robot_axis, column, robot, person
        )
    trail = trail_row(graph, person_var)
    if trail is not None:
        row, robot = trail
        person = graph.paths(person_var).states
        pairs = _rescore_line(graph, family, pairs, robot_axis, robot_axis, row, robot, person)
    return pairs, pair_vars


def _rescore_line(graph, family, pairs, robot_axis, axis, line, robot, person) -> np.ndarray:
    """``pairs`` with line ``line`` of ``axis`` scored on ``robot`` and ``person`` paired
    one to one along the other axis (the family's figure is whichever ``robot_axis`` says)."""
    context = graph.family_context
    if robot_axis == 0:
        scores = family(robot, person, **context)
    else:
        scores = family(person, robot, **context)
    pairs = np.array(pairs, dtype=float)
    index = [slice(None), slice(None)]
    index[axis] = line
    pairs[tuple(index)] = np.asarray(scores, float).reshape(-1)
    return pairs


def _scored_pairs(graph, score_pairs, f_states, l_states) -> np.ndarray:
    """A family's ``pairs`` scorer on every (figure, landmark) path pair (graph's scratch)."""
    context = graph.family_context
    pairs = score_pairs(
        f_states,
        l_states,
        dt=context["dt"],
        visibility=context["visibility"],
        scratch=_scratch(graph),
    )
    return np.asarray(pairs, float)


def _verb_pairs(graph, family, f_var, f_states, l_var, l_states):
    context = graph.family_context
    a, b = len(f_states), len(l_states)
    score_pairs = getattr(family.function, "pairs", None)
    if score_pairs is not None:  # shares the per-path work across the a x b pairs
        pairs = _scored_pairs(graph, score_pairs, f_states, l_states)
        return pairs.reshape(a, b), (f_var, l_var)
    pairs = family(np.repeat(f_states, b, axis=0), np.tile(l_states, (a, 1, 1)), **context)
    return np.asarray(pairs, float).reshape(a, b), (f_var, l_var)


def _verb_single(graph, family, f_var, f_states, l_var, l_states):
    context = graph.family_context
    if f_var is None and l_var is None:
        return np.asarray(family(f_states, l_states, **context), float).reshape(()), ()
    n = max(len(f_states), len(l_states))
    score_pairs = getattr(family.function, "pairs", None)
    if score_pairs is not None and f_var != l_var:  # a mover and a place: 1 x n or n x 1 pairs
        pairs = _scored_pairs(graph, score_pairs, f_states, l_states)
        return pairs.reshape(n), (f_var or l_var,)
    f_states = np.broadcast_to(f_states, (n, *f_states.shape[1:]))
    l_states = np.broadcast_to(l_states, (n, *l_states.shape[1:]))
    scores = np.asarray(family(f_states, l_states, **context), float).reshape(n)
    return scores, (f_var or l_var,)


@dataclass(frozen=True)
class RelationFactor(Factor):
    """p(sr_k | s_φk): the relation family on the chosen piece of the figure's path.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> relation = next(f for f in g.factors if f.kind == "relation")
    >>> relation.variables, g.log_table(relation).shape
    (('figure[1]', 'landmark[1]', 'segment[1]', 'robot_path'), (1, 1, 4, 13))
    """

    #: In "bring X to L" the landmark variable of the bring clause: when it grounds to a
    #: person, "to L" is scored on that person's path (they are what is brought to L).
    carried: str = ""
    #: In "meet X | in L" the landmark variable of the meet clause: when it grounds to a
    #: person, "in L" is scored where the robot is when it comes closest to that person
    #: (where they meet), whichever piece of its path Φ picks.
    meeting: str = ""

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        if self.meeting:
            return _meeting_table(self, graph)
        family = lookup("relation", self.family)
        k = self.sdc
        figure_var, segment_var = f"figure[{k}]", f"segment[{k}]"
        landmark_var = f"landmark[{k}]" if f"landmark[{k}]" in self.variables else None
        corr = tuple(v for v in (figure_var, landmark_var, segment_var) if v)
        if self.carried:
            corr = (*corr, self.carried)
        states = self.variables[len(corr) :]
        shape = tuple(len(graph.variables[v].labels) for v in self.variables)
        table = np.full(shape, -np.inf)
        landmarks = graph.domain_entities(landmark_var) if landmark_var else [None]
        segments = len(graph.variables[segment_var].labels)
        block = shape[len(corr) - 1 :] if not self.carried else shape[len(corr) - 2 :]
        block = block if not self.carried else (block[0], *block[2:])
        for i, fig in enumerate(graph.domain_entities(figure_var)):
            distinct, where, f_var = _pieces(graph, fig, segments)
            for j, mark in enumerate(landmarks):
                sub, sub_vars = _relation_scores(graph, family, distinct, where, f_var, mark)
                sub_vars = tuple(segment_var if v == "segment" else v for v in sub_vars)
                index = (i, j) if landmark_var else (i,)
                placed = _place(sub, sub_vars, (segment_var, *states), block)
                if not self.carried:
                    table[index] = placed
                    continue
                for c, carried in enumerate(graph.domain_entities(self.carried)):
                    person = graph.state_variable_of(carried)
                    table[(*index, slice(None), c)] = placed
                    if person not in states or mark is None or mark.kind == "person":
                        continue
                    # The brought person must reach L too: their path is scored, whichever
                    # future they take (their own continuation, or coming along).
                    own = _carried_scores(graph, family, graph.paths(person).states, mark)
                    n_robot = len(graph.variables["robot_path"].labels)
                    values = np.broadcast_to(own, (n_robot, len(own))).copy()
                    along = robot_dependent_column(graph, person)
                    if along is not None:
                        values[:, along[0]] = _carried_scores(graph, family, along[1], mark)
                    added = _place(values, ("robot_path", person), states, block[1:])
                    table[(*index, slice(None), c)] = placed + added
        return table


def _meeting_table(factor: RelationFactor, graph: GroundingGraph) -> np.ndarray:
    """The table of a place clause of a meet ("meet X | in L"; ``RelationFactor.meeting``).

    For a robot path and a future of person X, the meeting point is the robot's state at
    their closest approach from now on; the relation is scored on the robot standing there.
    For a meeting landmark that is not a person, the robot's whole path as usual.
    """
    family = lookup("relation", factor.family)
    k = factor.sdc
    landmark_var = f"landmark[{k}]" if f"landmark[{k}]" in factor.variables else None
    corr = tuple(v for v in (f"figure[{k}]", landmark_var, f"segment[{k}]", factor.meeting) if v)
    states = factor.variables[len(corr) :]
    shape = tuple(len(graph.variables[v].labels) for v in factor.variables)
    table = np.full(shape, -np.inf)
    robot = graph.paths("robot_path")
    future = robot.states[:, robot.history_steps - 1 :]
    points = graph.config.segment_points
    whole = robot.segments[:, -1]  # the whole path, for a meeting with no one to meet
    landmarks = graph.domain_entities(landmark_var) if landmark_var else [None]
    for j, mark in enumerate(landmarks):
        if mark is None or mark.region is None or mark.moves:
            continue  # a moving or missing place: impossible (the landmark prefers places)
        plain = np.asarray(family(whole, mark.region, **graph.family_context), float)
        for c, person in enumerate(graph.domain_entities(factor.meeting)):
            index = (0, j, slice(None), c) if landmark_var else (0, slice(None), c)
            variable = graph.state_variable_of(person)
            if variable is None or variable not in states:
                table[index] = _place(plain, ("robot_path",), states, table[index].shape[1:])
                continue
            people = graph.paths(variable).states[:, graph.paths(variable).history_steps - 1 :]
            gap = np.linalg.norm(future[:, None] - people[None], axis=-1)  # (N, M, T)
            closest = np.argmin(gap, axis=-1)  # the first of the nearest states
            where = np.take_along_axis(future[:, None], closest[..., None, None], axis=2)[:, :, 0]
            still = np.repeat(where.reshape(-1, 1, 2), points, axis=1)  # standing there
            scores = np.asarray(family(still, mark.region, **graph.family_context), float)
            values = scores.reshape(len(future), len(people))
            table[index] = _place(values, ("robot_path", variable), states, table[index].shape[1:])
    return table


def _carried_scores(graph: GroundingGraph, family, states: np.ndarray, mark: Entity):
    """The relation on a brought person's whole "comes along" path, one per robot path."""
    points = graph.paths("robot_path").segments.shape[2]
    pieces = whole_pieces(states, points)
    return np.asarray(family(pieces, mark.region, **graph.family_context), float).reshape(-1)


def _pieces(graph: GroundingGraph, figure: Entity, segments: int):
    variable = graph.state_variable_of(figure)
    paths = graph.paths(variable)
    if variable == "robot_path":
        # Every relation of the graph reads the same pieces: deduplicate them once.
        scratch = _scratch(graph)
        known = scratch.get(("distinct pieces", variable))
        if known is None:
            known = distinct_pieces(paths.segments, paths.segment_valid)
            scratch[("distinct pieces", variable)] = known
        return (*known, variable)
    # Another mover as figure: every segment label means its whole path.
    whole = paths.segments[:, -1:]
    n, _, k, _ = whole.shape
    pieces = np.broadcast_to(whole, (n, segments, k, 2))
    return (*distinct_pieces(pieces, np.ones((n, segments), dtype=bool)), variable)


def _scratch(graph: GroundingGraph) -> dict:
    # Shared per-graph work; a graph made some other way simply shares nothing.
    return getattr(graph, "_scratch", {})


def _relation_scores(graph, family, distinct, where, f_var, landmark: Entity | None):
    context = graph.family_context

    def score(region: Region) -> np.ndarray:
        if not len(distinct):
            return np.full(where.shape, -np.inf)
        values = np.asarray(family(distinct, region, **context), float).reshape(-1)
        return np.where(where >= 0, values[np.maximum(where, 0)], -np.inf)

    if landmark is None:  # "go away": relative to where the robot is now
        here = graph.paths("robot_path").states[0, graph.paths("robot_path").history_steps - 1]
        return score(Region.disc(here, 1.0)).T, ("segment", f_var)
    l_var = graph.state_variable_of(landmark)
    if l_var is None:
        return score(landmark.region).T, ("segment", f_var)
    ends = graph.paths(l_var).states[:, -1]
    sub = np.stack([score(Region.disc(end, PERSON_RADIUS)) for end in ends], axis=-1)
    if l_var == f_var:
        sub = np.einsum("nsn->sn", sub)
        return sub, ("segment", f_var)
    return np.transpose(sub, (1, 0, 2)), ("segment", f_var, l_var)
