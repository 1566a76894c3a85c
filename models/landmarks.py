"""Landmark families: p(phrase | entity) for places, objects and people (Eq. 4, last term).

Scores are log-probabilities from a small ladder of match strengths, until the learned
object-room co-occurrence statistics replace the hint table:

================  =============================================================  ========
match             example                                                        p
================  =============================================================  ========
exact             "the kitchen" ~ place kitchen (name or alias; plurals folded)   0.9
head noun         "the big kitchen", "the men's restroom" ~ kitchen, restroom     0.6
shared word       "the copy area" ~ "copy room"                                   0.3
object hint       "the kitchen" ~ a place holding a refrigerator                  0.2
generic person    "the person", "him" ~ any person                                0.5
none              (a user-visible warning is raised by the graph)                 1e-4
================  =============================================================  ========

Synonyms ("bathroom" = "restroom", "fridge" = "refrigerator") are folded before matching.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

import numpy as np

from factorgraph_nl.entities import Entity
from factorgraph_nl.models.registry import landmark, lookup

__all__ = [
    "EXACT",
    "GENERIC",
    "HEAD",
    "HINT",
    "OBJECT_ROOM_HINTS",
    "UNMATCHED",
    "WORD",
    "normalise",
    "object_landmark",
    "person_landmark",
    "place_landmark",
    "score_entities",
]

EXACT, HEAD, GENERIC, WORD, HINT = (math.log(p) for p in (0.9, 0.6, 0.5, 0.3, 0.2))
#: The low, finite log-probability of a phrase that matches nothing about an entity.
UNMATCHED = math.log(1e-4)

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
#: object class -> room words it hints at (a small table; learned statistics come later).
OBJECT_ROOM_HINTS: dict[str, tuple[str, ...]] = {
    "refrigerator": ("kitchen",),
    "microwave": ("kitchen",),
    "coffee machine": ("kitchen",),
    "sink": ("kitchen", "restroom"),
    "toilet": ("restroom",),
    "couch": ("lounge",),
    "television": ("lounge",),
    "printer": ("copy room", "office"),
    "desk": ("office",),
    "computer": ("office", "lab"),
    "whiteboard": ("conference room", "office"),
    "projector": ("conference room",),
    "bed": ("bedroom",),
}
_PEOPLE_WORDS = {"person", "people", "man", "woman", "guy", "lady", "someone", "somebody"}
_PEOPLE_WORDS |= {"human", "him", "her", "them", "they", "gentleman", "individual"}
_SPEAKER_WORDS = {"me", "myself", "speaker", "us"}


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
    words = [w for w in re.findall(r"[a-z0-9]+", text) if w not in _DETERMINERS]
    folded = []
    for word in words:
        word = _SYNONYMS.get(word, word)
        word = _SYNONYMS.get(_singular(word), _singular(word))
        folded.append(word)
    return " ".join(folded)


def _names(entity: Entity) -> list[str]:
    return [normalise(n) for n in (entity.name, *entity.aliases, entity.class_name or "") if n]


def _match(phrase: str, names: Sequence[str]) -> float:
    if not phrase:
        return UNMATCHED
    if phrase in names:
        return EXACT
    words = set(phrase.split())
    head = phrase.split()[-1]
    if any(name.split()[-1] == head or name == head for name in names if name):
        return HEAD
    if any(words & set(name.split()) for name in names):
        return WORD
    return UNMATCHED


@landmark("place")
def place_landmark(phrase: str, entities: Sequence[Entity]) -> np.ndarray:
    """log p(phrase | place): name/alias match, else a hint from the objects inside.

    Examples
    --------
    >>> from factorgraph_nl.entities import Entity
    >>> places = [Entity("kitchen", "place", "kitchen"),
    ...           Entity("room 3", "place", "room 3", contents=("refrigerator",))]
    >>> np.exp(place_landmark("the kitchen", places)).round(2).tolist()
    [0.9, 0.2]
    """
    phrase = normalise(phrase)
    scores = []
    for entity in entities:
        score = _match(phrase, _names(entity))
        hinted = {room for c in entity.contents for room in OBJECT_ROOM_HINTS.get(normalise(c), ())}
        if score == UNMATCHED and phrase and phrase in hinted:
            score = HINT
        scores.append(score)
    return np.array(scores, dtype=float)


@landmark("object")
def object_landmark(phrase: str, entities: Sequence[Entity]) -> np.ndarray:
    """log p(phrase | object): its name ("refrigerator 1") or class ("the fridge").

    Examples
    --------
    >>> from factorgraph_nl.entities import Entity
    >>> fridge = Entity("refrigerator 1", "object", "refrigerator 1", class_name="refrigerator")
    >>> np.exp(object_landmark("the fridge", [fridge])).round(2).tolist()
    [0.9]
    """
    phrase = normalise(phrase)
    return np.array([_match(phrase, _names(e)) for e in entities], dtype=float)


@landmark("person")
def person_landmark(phrase: str, entities: Sequence[Entity]) -> np.ndarray:
    """log p(phrase | person): name or role; "the person" and pronouns fit anyone; "me" the speaker.

    Examples
    --------
    >>> from factorgraph_nl.entities import Entity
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
    >>> from factorgraph_nl.entities import Entity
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
    return scores
