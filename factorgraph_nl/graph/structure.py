"""From SDCs and a world to the graph's structure: entities, domains of Φ, and factors.

The structure depends only on the command, the world and the people's names, never on
where anyone is; that is what lets :meth:`GroundingGraph.with_evidence` swap evidence
without touching the variables or factors.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from factorgraph_nl.errors import GraphError, LanguageError, UnknownNameError
from factorgraph_nl.graph.clearance import ClearanceFactor
from factorgraph_nl.graph.factors import (
    Factor,
    FigureFactor,
    LandmarkFactor,
    PriorFactor,
    RelationFactor,
    VerbFactor,
)
from factorgraph_nl.graph.routes import RouteFactor
from factorgraph_nl.graph.variables import person_path
from factorgraph_nl.language.routes import route_steps
from factorgraph_nl.models.landmarks import UNMATCHED, score_entities
from factorgraph_nl.models.registry import in_families, lookup, names
from factorgraph_nl.models.verb_roles import collects_landmark, modelled_verb
from factorgraph_nl.sdc import SDC
from factorgraph_nl.world.entities import NEARBY_PREFIX, Entity, PersonObservation, Region
from factorgraph_nl.world.path_config import CandidateConfig

__all__ = [
    "MEETING_PLACE_RELATIONS",
    "GroundingWarning",
    "StructurePlan",
    "UnmodelledWarning",
    "check_something_to_ground",
    "normalise_people",
    "plan_structure",
    "world_entities",
]

OBJECT_RADIUS = 0.5  # metres: the extent given to a detected object
#: Metres: how far from an object on an occupied cell the robot may stand when no pose
#: within arm's reach has room for it (the places file allows objects up to 1 m inside).
REACH_FALLBACK = 1.6
#: Relations that name where a meeting happens ("meet me | in the lounge"): after a ``meet``
#: clause they are scored where the robot meets its person (``RelationFactor.meeting``).
MEETING_PLACE_RELATIONS = frozenset({"in", "at", "into", "inside", "to"})
_MEETING_VERBS = frozenset({"meet"})
#: metres: objects this close outside a place count as "what is near it" (down-weighted).
NEARBY_DISTANCE = 2.0


class GroundingWarning(UserWarning):
    """A phrase matched nothing in the world (it grounds with a low probability).

    Examples
    --------
    >>> issubclass(GroundingWarning, UserWarning)
    True
    """


def world_entities(world: Any) -> list[Entity]:
    """Places (with the classes of the objects inside) and objects of ``world``.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> [(e.label, e.kind) for e in world_entities(corridor_world())]
    [('office', 'place'), ('kitchen', 'place'), ('lounge', 'place'), ('refrigerator 1', 'object')]
    """
    places = getattr(world, "places", None)
    if places is None:
        return []
    objects = list(getattr(places, "objects", ()))
    found = []
    for place in places.places:
        region = Region(place.polygon, place.centroid)
        inside, near = [], []
        for obj in objects:
            xy = np.asarray(obj.xy, float)
            if bool(place.contains(xy)):
                inside.append(obj.class_name)
            elif float(region.distance(xy)) <= NEARBY_DISTANCE:
                near.append(NEARBY_PREFIX + obj.class_name)
        contents = (*inside, *near)
        found.append(
            Entity(
                place.name,
                "place",
                place.name,
                tuple(place.aliases),
                region=region,
                contents=contents,
            )
        )
    occupancy = getattr(world, "map", None)
    for obj in objects:
        region = Region.disc(_standing_point(occupancy, obj.xy), OBJECT_RADIUS)
        found.append(Entity(obj.name, "object", obj.name, class_name=obj.class_name, region=region))
    return found


_STANDING: dict[tuple, np.ndarray] = {}


def _standing_point(occupancy: Any, xy: Any) -> np.ndarray:
    """Where the robot stands to be at an object: the object itself on a free cell, else
    the nearest free pose within arm's reach that sees it (a fridge is an obstacle to the
    laser that mapped it: "go to the refrigerator" ends next to it)."""
    point = np.asarray(xy, float)
    if occupancy is None or not hasattr(occupancy, "is_free") or bool(occupancy.is_free(point)):
        return point
    key = (id(occupancy), occupancy.shape, occupancy.resolution, float(point[0]), float(point[1]))
    if key not in _STANDING:
        from factorgraph_nl.world.reach import approach_point

        found = approach_point(occupancy, point)
        if found is None:  # deeper in than a robot's radius allows: the nearest pose there is
            found = approach_point(occupancy, point, reach=REACH_FALLBACK)
        _STANDING[key] = point if found is None else found
    return _STANDING[key]


def normalise_people(people: Any) -> dict[str, PersonObservation]:
    """Accept {name: (T0, 2) positions}, {name: PersonObservation} or a list of them.

    Examples
    --------
    >>> sorted(normalise_people({"bob": [[1.0, 2.0]]}))
    ['bob']
    """
    if people is None:
        return {}
    items = people.items() if isinstance(people, Mapping) else [(p.name, p) for p in people]
    found = {}
    for name, value in items:
        if not isinstance(value, PersonObservation):
            value = PersonObservation(str(name), np.asarray(value, dtype=float))
        if value.observed.ndim != 2 or value.observed.shape[1] != 2 or not len(value.observed):
            raise GraphError(
                "observed positions must be (T, 2)", value=name, fix="pass a (T, 2) array"
            )
        found[str(name)] = value
    return found


class StructurePlan:
    """The variables' correspondence domains and the factors of a command.

    Examples
    --------
    >>> StructurePlan().factors
    []
    """

    def __init__(self) -> None:
        self.domains: dict[str, tuple[str, ...]] = {}
        self.factors: list[Factor] = []
        self.warnings: list[str] = []
        self.people_used: list[str] = []


def _rank(scores: np.ndarray, config: CandidateConfig) -> list[int]:
    order = sorted(range(len(scores)), key=lambda i: (-scores[i], i))
    best = scores[order[0]]
    kept = [i for i in order if scores[i] >= best - config.landmark_margin]
    return kept[: config.max_landmarks]


def _landmark_query(sdc: SDC) -> str:
    if sdc.landmark_refers_to == "speaker":
        return "me"
    return (sdc.landmark_refers_to or sdc.landmark_text or "").lower()


class UnmodelledWarning(UserWarning):
    """A verb or spatial relation of the command has no family: its factor is neutral.

    Examples
    --------
    >>> issubclass(UnmodelledWarning, GroundingWarning)
    False
    """


def _relation_name(sdc: SDC) -> str | None:
    if not sdc.relation_name:
        return None
    try:
        return lookup("relation", sdc.relation_name).name
    except UnknownNameError:
        return None


def _unmodelled_verb(sdc: SDC) -> str | None:
    has_verb = bool(sdc.verb_lemma or sdc.verb_name)
    return (sdc.verb_name or sdc.verb_lemma) if has_verb and modelled_verb(sdc) is None else None


def check_something_to_ground(sdcs: Sequence[SDC]) -> None:
    """Raise when the command cannot be planned: a negated clause, or nothing but unknown verbs.

    A negated clause ("don't follow the nurse") raises LanguageError: no factor models
    negation, and planning its positive reading would do the opposite of the command.
    Unknown verbs are lenient when some clause still grounds (its verb factor is then
    neutral, with a warning), and raise UnknownNameError for "Dance." or "Spin.", where
    nothing would be left to plan.

    Examples
    --------
    >>> from factorgraph_nl.sdc import Phrase, SDC
    >>> dance = SDC(verb=Phrase("Dance", 0, 5), verb_lemma="dance", verb_name="dance")
    >>> check_something_to_ground([dance])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: unknown verb 'dance'...
    >>> go = SDC(verb=Phrase("Go", 0, 2), verb_lemma="go", verb_name="go")
    >>> check_something_to_ground([go])
    >>> from dataclasses import replace
    >>> check_something_to_ground([replace(go, negated=True)])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.LanguageError: a negated clause cannot be planned 'NOT Go'...
    """
    for sdc in sdcs:
        if sdc.negated:
            parts = [p for p in (sdc.verb, sdc.relation, sdc.landmark) if p is not None]
            words = [p.text for p in sorted(parts, key=lambda p: p.start)]  # as said
            said = " ".join(words)
            raise LanguageError(
                "a negated clause cannot be planned",
                value=said if said.lower().startswith(("not ", "never ")) else "NOT " + said,
                fix="say what the robot should do instead (e.g. 'avoid the nurse', "
                "'stay here', 'go to the lounge')",
            )
    routes = route_steps(sdcs)
    empty = [
        s
        for s, route in zip(sdcs, routes, strict=True)
        if _unmodelled_verb(s) and s.landmark is None and _relation_name(s) is None and not route
    ]
    if sdcs and len(empty) == len(sdcs):
        lookup("verb", _unmodelled_verb(empty[0]))  # raises UnknownNameError listing verbs


def _unmodelled_relation_warning(name: str) -> str:
    from factorgraph_nl.models.relations import UNMODELLED_RELATIONS

    reason = UNMODELLED_RELATIONS.get(name.lower())
    why = f" ({reason})" if reason else ""
    return (
        f"relation {name!r} is not modelled{why}; its factor is neutral (log 0) and the "
        f"clause grounds on its verb and landmark; modelled relations: "
        + ", ".join(n for n in names("relation") if lookup("relation", n).name == n)
    )


def _unmodelled_verb_warning(name: str) -> str:
    return (
        f"verb {name!r} is not modelled; its factor is neutral (log 0) and the clause "
        f"grounds on its relation and landmark; modelled verbs: " + ", ".join(names("verb"))
    )


def _person_group(
    k: int, opens: bool, domain: Sequence[str], entities
) -> tuple[str, list[str]] | None:
    # A clause whose verb ``opens`` a group (bring: its destinations; meet: its places),
    # with people in its landmark domain: (its landmark variable, their state variables).
    # Its verb-less clauses continue it; any other verb closes it.
    people = [
        person_path(entities[label].name) for label in domain if entities[label].kind == "person"
    ]
    if not opens or not people:
        return None
    return f"landmark[{k}]", people


def _movers(domain: Sequence[Entity], people: Sequence[str]) -> list[str]:
    used = {("robot_path" if e.kind == "robot" else person_path(e.name)) for e in domain if e.moves}
    order = ["robot_path", *(person_path(p) for p in people)]
    return [v for v in order if v in used]


def plan_structure(
    sdcs: Sequence[SDC], entities: Mapping[str, Entity], config: CandidateConfig
) -> StructurePlan:
    """Domains of Φ and the factors of every SDC (Eq. 4), plus the prior factors.

    Examples
    --------
    >>> from factorgraph_nl.sdc import Phrase
    >>> kitchen = Entity("kitchen", "place", "kitchen", region=Region.disc((0, 0), 1))
    >>> robot = Entity("you", "robot", "you")
    >>> sdc = SDC(verb=Phrase("go", 0, 2), relation=Phrase("to", 3, 5),
    ...           landmark=Phrase("the kitchen", 6, 17), verb_name="go", relation_name="to")
    >>> s = plan_structure([sdc], {"you": robot, "kitchen": kitchen}, CandidateConfig())
    >>> [f.name for f in s.factors]
    ['sdc0.figure', 'sdc0.verb', 'sdc0.relation', 'sdc0.landmark', 'clearance.robot_path',
     'prior.robot_path']
    >>> s.domains
    {'figure[0]': ('you',), 'landmark[0]': ('kitchen',)}
    """
    check_something_to_ground(sdcs)
    plan = StructurePlan()
    notes: list[str] = []
    everything = list(entities.values())
    people = [e.name for e in everything if e.kind == "person"]
    movers = [e for e in everything if e.moves]
    landmarks = [e for e in everything if e.kind == "person"]
    landmarks += [e for e in everything if e.kind in ("place", "object")]
    used: set[str] = set()
    bringing: tuple[str, list[str]] | None = None  # the open bring clause: its landmark, people
    meeting: tuple[str, list[str]] | None = None  # the open meet clause: its landmark, people
    routes = route_steps(sdcs)
    for k, sdc in enumerate(sdcs):
        fig = f"figure[{k}]"
        figure_text = sdc.figure.lower if sdc.figure is not None else None
        if figure_text is None:
            plan.domains[fig] = ("you",)
        else:
            scores = score_entities("figure", figure_text, movers)
            if scores.max() <= UNMATCHED:
                plan.warnings.append(f"figure {figure_text!r} matches nobody; using the robot")
                plan.domains[fig] = ("you",)
            else:
                plan.domains[fig] = tuple(movers[i].label for i in _rank(scores, config))
        domain = [entities[label] for label in plan.domains[fig]]
        plan.factors.append(
            FigureFactor(
                f"sdc{k}.figure",
                "figure",
                k,
                (fig,),
                "figure",
                figure_text or "you",
                query=figure_text,
            )
        )
        if routes[k] is not None:  # a turn, a door, the hall: scored as data (graph/routes.py)
            parts = [p for p in (sdc.verb, sdc.relation, sdc.landmark) if p is not None]
            words = [p.text for p in sorted(parts, key=lambda p: p.start)]  # as said
            plan.factors.append(
                RouteFactor(
                    f"sdc{k}.route", "relation", k, ("robot_path",), "route", " ".join(words)
                )
            )
            used.add("robot_path")
            bringing = meeting = None
            continue
        landmark = None
        if sdc.landmark is not None:
            landmark = f"landmark[{k}]"
            query = _landmark_query(sdc)
            if not landmarks:
                raise GraphError(
                    "nothing in the world can ground the landmark",
                    value=sdc.landmark_text,
                    fix="give the world places or objects, or the scenario people",
                )
            scores = score_entities("landmark", query, landmarks)
            if scores.max() <= UNMATCHED:
                plan.warnings.append(
                    f"no place, object or person matches {sdc.landmark_text!r}; it grounds to "
                    f"the first {config.max_landmarks} entities with a low probability"
                )
            plan.domains[landmark] = tuple(landmarks[i].label for i in _rank(scores, config))
            domain = domain + [entities[label] for label in plan.domains[landmark]]
        state = _movers(domain, people)
        verb = modelled_verb(sdc)
        if _unmodelled_verb(sdc):
            notes.append(_unmodelled_verb_warning(_unmodelled_verb(sdc)))
        if verb is not None:
            corr = (fig, landmark) if landmark else (fig,)
            plan.factors.append(
                VerbFactor(
                    f"sdc{k}.verb",
                    "verb",
                    k,
                    (*corr, *state),
                    verb,
                    sdc.verb.lower if sdc.verb else verb,
                )
            )
        family = _relation_name(sdc)
        if sdc.relation_name and family is None:
            notes.append(_unmodelled_relation_warning(sdc.relation_name))
        if family is not None:
            segment = f"segment[{k}]"
            corr = (fig, landmark, segment) if landmark else (fig, segment)
            relation_state = state if "robot_path" in state else ["robot_path", *state]
            carried = met = ""
            if bringing is not None and plan.domains[fig] == ("you",):
                # "bring X to L": the destination is X's too (scored on X's path).
                carried, brought = bringing
                corr = (*corr, carried)
                relation_state = list(dict.fromkeys([*relation_state, *brought]))
                state = list(dict.fromkeys([*state, *brought]))
            elif (
                meeting is not None
                and verb is None
                and plan.domains[fig] == ("you",)
                and sdc.relation_name.lower() in MEETING_PLACE_RELATIONS
            ):
                # "meet X | in L": the robot is in L where it meets X, not anywhere on its way.
                met, met_people = meeting
                corr = (*corr, met)
                relation_state = list(dict.fromkeys([*relation_state, *met_people]))
                state = list(dict.fromkeys([*state, *met_people]))
            plan.factors.append(
                RelationFactor(
                    f"sdc{k}.relation",
                    "relation",
                    k,
                    (*corr, *relation_state),
                    sdc.relation_name.lower(),
                    sdc.relation.lower if sdc.relation else family,
                    carried=carried,
                    meeting=met,
                )
            )
        if verb is not None:
            landmark_domain = plan.domains.get(landmark or "", ())
            bringing = _person_group(k, collects_landmark(verb), landmark_domain, entities)
            meeting = _person_group(
                k, in_families("verb", verb, _MEETING_VERBS), landmark_domain, entities
            )
        if landmark is not None:
            plan.factors.append(
                LandmarkFactor(
                    f"sdc{k}.landmark",
                    "landmark",
                    k,
                    (landmark,),
                    "landmark",
                    sdc.landmark_text or "",
                    query=_landmark_query(sdc),
                )
            )
        used.update(state)
    # Everyone observed, named or not, is room the robot's path leaves (graph/clearance.py).
    plan.factors.append(
        ClearanceFactor("clearance.robot_path", "prior", None, ("robot_path",), "clearance")
    )
    plan.factors.append(PriorFactor("prior.robot_path", "prior", None, ("robot_path",), "robot"))
    for name in people:
        if person_path(name) in used:
            plan.people_used.append(name)
            plan.factors.append(
                PriorFactor(
                    f"prior.{person_path(name)}", "prior", None, (person_path(name),), "person"
                )
            )
    for message in plan.warnings:
        warnings.warn(message, GroundingWarning, stacklevel=3)
    for message in dict.fromkeys(notes):
        warnings.warn(message, UnmodelledWarning, stacklevel=3)
    plan.warnings.extend(dict.fromkeys(notes))
    return plan
