"""How the judge reads a command's SDCs: the judged verb of each, and which SDCs form a clause.

- The verb is the SDC's lemma, normalised to one of the five verbs (``escort`` -> bring,
  ``walk`` -> go, see :func:`normalise_verb`); a missing verb is ``go``.
- A clause without a verb whose relation is a destination (to, into, in, at, ...) right
  after a follow/meet/avoid/bring clause is that clause's ``to L``/``at L``: "Follow the
  person | to the kitchen" is one clause.

The rules that judge each clause are :mod:`factorgraph_nl.sim.judge`'s.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

__all__ = [
    "DESTINATION_RELATIONS",
    "JUDGED_VERBS",
    "PERSON_VERBS",
    "VERB_SYNONYMS",
    "Clause",
    "group_clauses",
    "normalise_verb",
]

#: The five verbs the judge has rules for.
JUDGED_VERBS: tuple[str, ...] = ("go", "follow", "meet", "avoid", "bring")
#: The verbs whose landmark is a person.
PERSON_VERBS = frozenset({"follow", "meet", "avoid", "bring", "wait"})
#: Relations that name where a person verb's clause ends ("follow the nurse | to L").
DESTINATION_RELATIONS = frozenset(
    {"to", "into", "in", "at", "inside", "onto", "on", "within", "until"}
)
#: Fallback lemma -> verb table, used when the language package's table is not importable.
VERB_SYNONYMS: dict[str, str] = {
    **dict.fromkeys(["go", "walk", "head", "move", "drive", "come", "run", "travel"], "go"),
    **dict.fromkeys(["proceed", "navigate", "return", "reach", "hurry"], "go"),
    **dict.fromkeys(["follow", "trail", "tail", "chase", "shadow", "pursue"], "follow"),
    **dict.fromkeys(["bring", "escort", "take", "lead", "guide", "accompany", "usher"], "bring"),
    **dict.fromkeys(["avoid", "evade", "dodge", "elude", "stay away from", "flee"], "avoid"),
    **dict.fromkeys(["meet", "find", "join", "greet", "intercept", "approach"], "meet"),
}
_BRING_WITH_PERSON = frozenset({"walk", "drive", "take", "get", "move"})
_GO_WITH_RELATION = frozenset({"get"})


@functools.cache
def _verb_table() -> dict[str, str]:
    try:
        from factorgraph_nl.language.lexicon import VERB_NAMES, VERB_RELATIONS

        implied = {lemma: verb for lemma, (verb, _) in VERB_RELATIONS.items()}
        return {**VERB_SYNONYMS, **VERB_NAMES, **implied}
    except Exception:  # the language package is optional for judging
        return VERB_SYNONYMS


def normalise_verb(
    lemma: str | None, *, person_object: bool = False, relation: str | None = None
) -> str:
    """The judged verb for a lemma: :data:`VERB_SYNONYMS`, extended by the language
    package's tables (``factorgraph_nl.language.lexicon.VERB_NAMES``, and the verbs of
    ``VERB_RELATIONS``: "leave" is go) when it is importable.

    ``person_object``: the landmark is a person, so "take"/"walk the visitor" is bring.
    ``relation``: the clause's relation; "get" with one and no person is go ("get out of
    the kitchen").

    Examples
    --------
    >>> normalise_verb("escort"), normalise_verb(None), normalise_verb("take", person_object=True)
    ('bring', 'go', 'bring')
    >>> normalise_verb("get", relation="out of"), normalise_verb("get", person_object=True)
    ('go', 'bring')
    """
    if lemma is None:
        return "go"
    key = " ".join(lemma.lower().split())
    if person_object and key in _BRING_WITH_PERSON:
        return "bring"
    if relation is not None and key in _GO_WITH_RELATION:
        return "go"
    return _verb_table().get(key, key)


@dataclass
class Clause:
    """One judged clause: its SDCs (indices), verb lemma, relation, landmark, destination.

    Examples
    --------
    >>> Clause([0], "follow", None, "the nurse").destination is None
    True
    """

    sdcs: list[int]
    lemma: str | None
    relation: str | None
    landmark: str | None
    destination: tuple[int, str | None, str] | None = None  # (sdc index, relation, landmark)
    #: The SDC whose landmark is the clause's landmark, when not the first ("wait there |
    #: for Alice": the second).
    head: int | None = None

    @property
    def landmark_sdc(self) -> int:
        """The index of the SDC whose landmark the clause's ``landmark`` is.

        Examples
        --------
        >>> Clause([0, 1], "wait", "for", "alice", head=1).landmark_sdc
        1
        """
        return self.sdcs[0] if self.head is None else self.head


def group_clauses(sdcs: Sequence[Mapping[str, Any]]) -> list[Clause]:
    """The clauses of a command: a verbless destination SDC joins the person clause before it.

    A verbless "for P" after a wait ("wait at the elevators | for Tom", "wait there | for
    Alice") is whom it waits for: the clause is "wait for P", with the wait's own place as
    its destination, as "wait for Tom | at the elevators" is.

    Examples
    --------
    >>> sdcs = [{"verb": "follow", "relation": None, "landmark": "the nurse"},
    ...         {"verb": None, "relation": "to", "landmark": "the kitchen"}]
    >>> [(c.sdcs, c.destination) for c in group_clauses(sdcs)]
    [([0, 1], (1, 'to', 'the kitchen'))]
    >>> wait = [{"verb": "wait", "relation": None, "landmark": "there"},
    ...         {"verb": None, "relation": "for", "landmark": "alice"}]
    >>> [(c.relation, c.landmark, c.landmark_sdc, c.destination) for c in group_clauses(wait)]
    [('for', 'alice', 1, (0, 'at', 'there'))]
    """
    clauses: list[Clause] = []
    for k, sdc in enumerate(sdcs):
        lemma, relation, landmark = sdc.get("verb"), sdc.get("relation"), sdc.get("landmark")
        previous = clauses[-1] if clauses else None
        if (
            lemma is None
            and previous is not None
            and previous.destination is None
            and relation in DESTINATION_RELATIONS
            and landmark is not None
            and normalise_verb(previous.lemma, person_object=True) in PERSON_VERBS
        ):
            previous.destination = (k, relation, landmark)
            previous.sdcs.append(k)
            continue
        if (
            lemma is None
            and previous is not None
            and previous.destination is None
            and previous.head is None
            and relation == "for"
            and landmark is not None
            and normalise_verb(previous.lemma) == "wait"
            and previous.relation != "for"
        ):
            if previous.landmark is not None:
                where = previous.relation or "at"
                previous.destination = (previous.sdcs[0], where, previous.landmark)
            previous.relation, previous.landmark, previous.head = "for", landmark, k
            previous.sdcs.append(k)
            continue
        clauses.append(Clause([k], lemma, relation, landmark))
    return clauses
