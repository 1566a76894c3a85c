"""Landmark families: p(phrase | entity) for places, objects and people (Eq. 4, last term).

Scores are log-probabilities from a small ladder of match strengths, and, as in the paper
(Sec. 4.2), from object-to-room co-occurrence statistics: "the kitchen" grounds where the
refrigerator is even when no place is named kitchen. The statistics are
:func:`~factorgraph_nl.models.object_rooms.room_given_object`, P(room | object class),
derived from the Housekeep and ProcTHOR placement data (see ``models/object_rooms.py``).

==============  ===========================================================  ============
match           example                                                      p
==============  ===========================================================  ============
exact           "the kitchen" ~ place kitchen (name, alias; plurals folded)  0.9
                "the fridge" ~ an object of class refrigerator
head noun       "the big kitchen", "the men's restroom" ~ kitchen, restroom  0.6
room type       "the bathroom" ~ place "women's restroom"                    0.6
objects inside  "the kitchen" ~ a room of no known type with a refrigerator  0.9·P(r|c)
objects near    ... the refrigerator stands within 2 m outside that room     0.225·P(r|c)
generic person  "the person", "him" ~ any person                             0.5
shared word     "the copy area" ~ "copy room"                                0.3
object's room   "the copier" ~ a printer room with no copier known in it     0.25·P(r|c)
room's object   "the kitchen" ~ the refrigerator object itself               0.25·P(r|c)
none            (a user-visible warning is raised by the graph)              1e-4
==============  ===========================================================  ============

P(r|c) is P(room | object class) from the table. Every score is the best rule that applies,
floored at the unmatched probability, so a phrase that matches nothing stays finite. A
place whose own name or alias names another room type than the phrase ("the copy room"
against the "men's room", "the kitchen" against a restroom holding a sink) matches only by
its exact name; a place of the phrase's room type scores as a head-noun match whatever is
in it. Generic head nouns ("room", "area") are not head-noun matches. Synonyms ("bathroom"
= "restroom", "fridge" = "refrigerator") are folded before matching.

A room number ("32-331") is one token and must appear whole in a name: "room 32-331" matches
nothing about 32-333. When the phrase names some entity outright (its name, an alias, an
object's class; failing those, "the person"/"him" names every person), every other entity
scores as unmatched, so no head-noun, shared-word or object-statistics match can compete with
it ("the women's restroom" is not the men's restroom, "the guest" not the "guest room"), except
a place the phrase names less specifically: one of its names has the phrase's head and all its
words ("the restroom" still fits the "women's restroom" when the men's has the alias), unless
the phrase is some entity's own name ("the lobby" is the lobby, not the elevators' alias
"elevator lobby").
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from functools import lru_cache

import numpy as np

from factorgraph_nl.models import object_rooms
from factorgraph_nl.models.registry import landmark, lookup
from factorgraph_nl.world.entities import Entity

__all__ = [
    "EXACT",
    "GENERIC",
    "HEAD",
    "INSIDE_WEIGHT",
    "NEARBY_WEIGHT",
    "OBJECT_ROOM_WEIGHT",
    "UNMATCHED",
    "WORD",
    "named_entities",
    "names_entity",
    "normalise",
    "object_landmark",
    "person_landmark",
    "place_landmark",
    "score_entities",
]

EXACT, HEAD, GENERIC, WORD = (math.log(p) for p in (0.9, 0.6, 0.5, 0.3))
#: The low, finite log-probability of a phrase that matches nothing about an entity.
UNMATCHED = math.log(1e-4)
#: p = INSIDE_WEIGHT · P(room | object) for a place holding an object of that class.
INSIDE_WEIGHT = 0.9
#: Extra factor for an object just outside the place (the place is only near it).
NEARBY_WEIGHT = 0.25
#: p = OBJECT_ROOM_WEIGHT · P(room | class) linking an object and a room type either way.
#: Low enough (log(0.9 / (0.25 · 0.88)) = 1.4 nats) that the refrigerator drops out of the
#: candidates of "the kitchen" when a place matches, as the graph keeps 1.2 nats of margin.
OBJECT_ROOM_WEIGHT = 0.25

_DETERMINERS = {"the", "a", "an", "this", "that", "these", "those", "my", "your", "our"}
_DETERMINERS |= {"his", "her", "their", "its", "some", "any", "one"}
_SYNONYMS = {
    "bathroom": "restroom",
    "washroom": "restroom",
    "lavatory": "restroom",
    "toilets": "restroom",
    "wc": "restroom",
    "loo": "restroom",
    "kitchenette": "kitchen",
    "hallway": "hall",
    "corridor": "hall",
    "lift": "elevator",
    "fridge": "refrigerator",
    "tv": "television",
    "sofa": "couch",
    "stair": "stairs",
    "staircase": "stairs",
    "stairwell": "stairs",
}
# Head nouns too generic to identify a place on their own ("the break room" ~ "men's room").
_GENERIC_HEADS = frozenset({"room", "area", "space", "place", "zone", "spot"})
_PEOPLE_WORDS = {"person", "people", "man", "woman", "guy", "lady", "someone", "somebody"}
_PEOPLE_WORDS |= {"human", "him", "her", "them", "they", "gentleman", "individual"}
_SPEAKER_WORDS = {"me", "myself", "speaker", "us"}
# A word, or a room number kept whole with its hyphens ("32-331", "32-g882").
_TOKEN = re.compile(r"[a-z0-9]*[0-9][a-z0-9]*(?:-[a-z0-9]+)+|[a-z0-9]+")


def _singular(word: str) -> str:
    if len(word) > 3 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 3 and word.endswith(("ses", "xes", "ches", "shes")):
        return word[:-2]
    if len(word) > 2 and word.endswith("s") and not word.endswith(("ss", "us")):
        return word[:-1]
    return word


def normalise(phrase: str | None) -> str:
    """Lower case, no punctuation or determiners, synonyms and plurals folded.

    Examples
    --------
    >>> normalise("The Bathrooms")
    'restroom'
    >>> normalise("my office's kitchenette")
    'office kitchen'
    """
    if not phrase:
        return ""
    text = re.sub(r"'s\b", "", phrase.lower())
    words = [w for w in _TOKEN.findall(text) if w not in _DETERMINERS]
    folded = []
    for word in words:
        if not _is_number(word):  # "32-331" is one token, never singularised or folded
            word = _SYNONYMS.get(word, word)
            word = _SYNONYMS.get(_singular(word), _singular(word))
        folded.append(word)
    return " ".join(folded)


def _is_number(word: str) -> bool:
    return any(c.isdigit() for c in word)


def _numbers(phrase: str) -> set[str]:
    return {w for w in phrase.split() if _is_number(w)}


def _numbers_agree(phrase: str, names: Sequence[str]) -> bool:
    """A number in the phrase ("room 32-331") must appear whole in one of the names."""
    wanted = _numbers(phrase)
    return not wanted or any(wanted <= set(name.split()) for name in names)


def _names(entity: Entity) -> list[str]:
    return [normalise(n) for n in (entity.name, *entity.aliases, entity.class_name or "") if n]


def _match(phrase: str, names: Sequence[str]) -> float:
    if not phrase:
        return UNMATCHED
    if phrase in names:
        return EXACT
    if not _numbers_agree(phrase, names):
        return UNMATCHED  # "room 32-331" is not "room 32-333", however many words they share
    words = set(phrase.split())
    head = phrase.split()[-1]
    if head not in _GENERIC_HEADS and any(name.split()[-1] == head for name in names if name):
        return HEAD
    if any((words - _GENERIC_HEADS) & set(name.split()) for name in names):
        return WORD
    return UNMATCHED


@lru_cache(maxsize=4096)
def _room(text: str) -> str | None:
    return object_rooms.canonical_room(text) if text else None


@lru_cache(maxsize=4096)
def _object_class(text: str) -> str | None:
    return object_rooms.canonical_object(text) if text else None


@lru_cache(maxsize=1024)
def _room_probability(class_name: str, room: str) -> float:
    return object_rooms.room_given_object(class_name).get(room, 0.0)


def _log(p: float) -> float:
    return math.log(p) if p > 0 else -math.inf


def _place_score(raw: str, phrase: str, entity: Entity) -> float:
    if not _numbers_agree(phrase, _names(entity)):
        return UNMATCHED
    room = _room(raw)
    labels = [n for n in (entity.name, *entity.aliases) if n]
    place_rooms = {r for r in map(_room, labels) if r}
    if room is not None and place_rooms and room not in place_rooms:
        # The place's own name says it is another room type ("the copy room" is not the
        # "men's room", the sink does not make a restroom a kitchen): only names count.
        return UNMATCHED if phrase not in _names(entity) else EXACT
    score = _match(phrase, _names(entity))
    if room is not None and place_rooms:
        score = max(score, HEAD)  # same room type under another name; objects add nothing
    elif room is not None:
        inside = max((_room_probability(c, room) for c in entity.inside), default=0.0)
        near = max((_room_probability(c, room) for c in entity.nearby), default=0.0)
        score = max(score, _log(INSIDE_WEIGHT * max(inside, NEARBY_WEIGHT * near)))
    elif place_rooms and (named := _object_class(raw)) is not None:
        # "the copier" with no copier about: the places of the room type copiers are in.
        best = max(_room_probability(named, r) for r in place_rooms)
        score = max(score, _log(OBJECT_ROOM_WEIGHT * best))
    return max(score, UNMATCHED)


@landmark("place")
def place_landmark(phrase: str, entities: Sequence[Entity]) -> np.ndarray:
    """log p(phrase | place): name/alias/room-type match, else what the objects in it suggest.

    Examples
    --------
    >>> from factorgraph_nl.world.entities import Entity
    >>> places = [Entity("kitchen", "place", "kitchen"),
    ...           Entity("room 3", "place", "room 3", contents=("refrigerator",)),
    ...           Entity("room 4", "place", "room 4", contents=("couch",))]
    >>> p = np.exp(place_landmark("the kitchen", places))
    >>> bool(p[0] > p[1] > p[2])
    True
    """
    raw = (phrase or "").lower()
    folded = normalise(phrase)
    if not folded:
        return np.full(len(entities), UNMATCHED)
    return np.array([_place_score(raw, folded, e) for e in entities], dtype=float)


def _object_score(raw: str, phrase: str, room: str | None, entity: Entity) -> float:
    if not _numbers_agree(phrase, _names(entity)):
        return UNMATCHED
    score = _match(phrase, _names(entity))
    if entity.class_name:
        named = _object_class(raw)
        if named is not None and named == _object_class(entity.class_name.lower()):
            score = EXACT
        elif room is not None:
            room_p = _room_probability(entity.class_name, room)
            score = max(score, _log(OBJECT_ROOM_WEIGHT * room_p))
    return max(score, UNMATCHED)


@landmark("object")
def object_landmark(phrase: str, entities: Sequence[Entity]) -> np.ndarray:
    """log p(phrase | object): its name or class ("the fridge"), or a room it stands for.

    Examples
    --------
    >>> from factorgraph_nl.world.entities import Entity
    >>> fridge = Entity("refrigerator 1", "object", "refrigerator 1", class_name="refrigerator")
    >>> np.exp(object_landmark("the fridge", [fridge])).round(2).tolist()
    [0.9]
    >>> bool(np.exp(object_landmark("the kitchen", [fridge]))[0] > 0.2)
    True
    """
    raw = (phrase or "").lower()
    folded = normalise(phrase)
    if not folded:
        return np.full(len(entities), UNMATCHED)
    room = _room(raw)
    return np.array([_object_score(raw, folded, room, e) for e in entities], dtype=float)


@landmark("person")
def person_landmark(phrase: str, entities: Sequence[Entity]) -> np.ndarray:
    """log p(phrase | person): name or role; "the person" and pronouns fit anyone; "me" the speaker.

    Examples
    --------
    >>> from factorgraph_nl.world.entities import Entity
    >>> people = [Entity("bob", "person", "bob", aliases=("visitor",)),
    ...           Entity("ann", "person", "ann", speaker=True)]
    >>> np.exp(person_landmark("the visitor", people)).round(2).tolist()
    [0.9, 0.0]
    >>> np.exp(person_landmark("me", people)).round(2).tolist()
    [0.0, 0.9]
    >>> np.exp(person_landmark("the person", people)).round(2).tolist()
    [0.5, 0.5]
    """
    phrase = normalise(phrase)
    scores = []
    for entity in entities:
        if phrase in _SPEAKER_WORDS:
            scores.append(EXACT if entity.speaker else UNMATCHED)
            continue
        score = _match(phrase, _names(entity))
        if score == UNMATCHED and phrase and phrase.split()[-1] in _PEOPLE_WORDS:
            score = GENERIC
        scores.append(score)
    return np.array(scores, dtype=float)


def score_entities(kind: str, phrase: str, entities: Sequence[Entity], **context) -> np.ndarray:
    """Score ``entities`` (any kinds) with the ``kind`` ("landmark"/"figure") family per kind.

    Examples
    --------
    >>> from factorgraph_nl.world.entities import Entity
    >>> mixed = [Entity("you", "robot", "you"), Entity("kitchen", "place", "kitchen")]
    >>> np.exp(score_entities("landmark", "the kitchen", mixed[1:])).round(2).tolist()
    [0.9]
    >>> score_entities("figure", None, mixed[:1]).tolist()
    [0.0]
    """
    scores = np.full(len(entities), -np.inf)
    by_kind: dict[str, list[int]] = {}
    for i, entity in enumerate(entities):
        by_kind.setdefault(entity.kind, []).append(i)
    for entity_kind, index in by_kind.items():
        family = lookup(kind, entity_kind)
        values = np.asarray(family(phrase, [entities[i] for i in index], **context), dtype=float)
        scores[index] = values.reshape(len(index))
    if kind == "landmark":
        named = named_entities(phrase, entities)
        if named.any():
            # What the phrase names outright wins over every partial or statistical match: the
            # "men's restroom" (same head noun) is not "the women's restroom", the study (alias
            # "guest room") is not "the guest", a room with a projector is not "the seminar room".
            # Only a place it names less specifically stays ("the restroom" ~ women's restroom).
            # Not even that when a place's own name is the phrase: "the lobby" is the lobby,
            # not the elevators' alias "elevator lobby".
            folded = normalise(phrase)
            own_name = any(normalise(entities[i].name) == folded for i in np.flatnonzero(named))
            for i in np.flatnonzero(~named):
                if own_name or not _names_less_specifically(folded, entities[i]):
                    scores[i] = min(scores[i], UNMATCHED)
            # "The elevators" is the place of that name, not one of the elevator objects in
            # it: an object named only by its class yields to a place it lies in.
            rooms = [
                e
                for e in (entities[i] for i in np.flatnonzero(named))
                if e.kind == "place" and normalise(e.name) == folded
            ]
            inside = {c for room in rooms for c in room.inside}
            for i in np.flatnonzero(named):
                entity = entities[i]
                if (
                    entity.kind == "object"
                    and entity.class_name in inside
                    and normalise(entity.name) != folded
                ):
                    scores[i] = min(scores[i], UNMATCHED)
    return scores


def _names_less_specifically(phrase: str, entity: Entity) -> bool:
    """A name of ``entity`` has the phrase's head noun and every one of its words."""
    words = phrase.split()
    return any(
        name.split()[-1] == words[-1] and set(words) <= set(name.split())
        for name in _names(entity)
        if name
    )


def names_entity(phrase: str | None, entity: Entity) -> bool:
    """Whether ``phrase`` names ``entity`` outright: its name, an alias, or an object's class.

    Examples
    --------
    >>> from factorgraph_nl.world.entities import Entity
    >>> study = Entity("study", "place", "study", aliases=("guest room",))
    >>> names_entity("the guest room", study), names_entity("the guest", study)
    (True, False)
    >>> fridge = Entity("fridge 1", "object", "fridge 1", class_name="refrigerator")
    >>> names_entity("the refrigerator", fridge)
    True
    """
    folded = normalise(phrase)
    if not folded:
        return False
    if folded in _names(entity):
        return True
    if entity.kind == "object" and entity.class_name:
        named = _object_class((phrase or "").lower())
        return named is not None and named == _object_class(entity.class_name.lower())
    return False


def named_entities(phrase: str | None, entities: Sequence[Entity]) -> np.ndarray:
    """Boolean mask of the ``entities`` that ``phrase`` names outright (:func:`names_entity`).

    If it names none of them but its head is a person word ("the person", "the man"), it names
    every person: a phrase for someone present never grounds to a place by a shared word.

    Examples
    --------
    >>> from factorgraph_nl.world.entities import Entity
    >>> rooms = [Entity("men's restroom", "place", "men's restroom"),
    ...          Entity("women's restroom", "place", "women's restroom")]
    >>> named_entities("the women's restroom", rooms).tolist()
    [False, True]
    >>> scene = [Entity("guest", "person", "guest"), Entity("man", "person", "man"),
    ...          Entity("study", "place", "study", aliases=("guest room",))]
    >>> named_entities("the man", scene).tolist(), named_entities("the person", scene).tolist()
    ([False, True, False], [True, True, False])
    """
    named = np.array([names_entity(phrase, e) for e in entities], dtype=bool)
    folded = normalise(phrase)
    if not named.any() and folded and folded.split()[-1] in _PEOPLE_WORDS:
        named = np.array([e.kind == "person" for e in entities], dtype=bool)
    return named
