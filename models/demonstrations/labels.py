"""Labels of the demonstration corpus: which demonstrations are examples of which word.

A demonstration of verb V (kind ``"V"``) is a positive of V and a negative of every other
verb, as in the paper, except where the other verb could describe it too
(:data:`VERB_AMBIGUOUS`). A near miss (``"V/what"``: a demonstrator doing something else
where V was expected) is a negative of every verb it is not ambiguous for. A spoiled
demonstration (``"V~corruption"``, :mod:`.corruptions`) is a negative of V only. Relation
demonstrations work the same way with :data:`RELATION_ALSO` and :data:`RELATION_AMBIGUOUS`.
No label is computed from the paths: it is the demonstrator's intent.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "RELATION_ALSO",
    "RELATION_AMBIGUOUS",
    "VERB_ALSO",
    "VERB_AMBIGUOUS",
    "VERB_NEGATIVES",
    "labels_for",
    "positive_kinds",
]

#: verb -> kinds that are neither positive nor negative for it (meeting a person who stands
#: still is going to them).
VERB_AMBIGUOUS: dict[str, frozenset[str]] = {
    "go": frozenset({"meet"}),
    "meet": frozenset({"go"}),
}
#: verb -> kinds that also count as its positives. "go" is scored against the figure's own
#: end point (the relation says where), so going elsewhere is still a going.
VERB_ALSO: dict[str, frozenset[str]] = {"go": frozenset({"go/elsewhere"})}
#: verb -> its only negative kinds (the rest are left out): every other demonstrator moves
#: the figure, and a move is a going.
VERB_NEGATIVES: dict[str, frozenset[str]] = {
    "go": frozenset({"go/stay", "go/fidget", "meet/close", "meet/linger"})
}
#: relation -> kinds that also count as its positives.
RELATION_ALSO: dict[str, frozenset[str]] = {
    "to": frozenset({"into"}),
    "into": frozenset({"to"}),
    "towards": frozenset({"to", "into"}),
    "from": frozenset({"out of"}),
    "in": frozenset({"still/inside"}),
    "near": frozenset({"still/near"}),
}
#: relation -> kinds left out of its negatives (they could be described by it too).
RELATION_AMBIGUOUS: dict[str, frozenset[str]] = {
    "to": frozenset({"in", "still/inside"}),
    "into": frozenset({"in", "still/inside"}),
    "in": frozenset({"to", "into"}),
    "towards": frozenset({"near"}),
    "near": frozenset({"towards", "to", "into", "in", "by", "past", "around", "still/inside"}),
    "by": frozenset({"past", "near", "around", "still/near"}),
    "past": frozenset({"by"}),
    "through": frozenset({"across", "down", "along"}),
    "across": frozenset({"through"}),
    "along": frozenset({"down"}),
    "down": frozenset({"along", "through"}),
    "from": frozenset({"away from"}),
    "away from": frozenset({"from", "out of"}),
    "out of": frozenset({"from", "away from"}),
}


def positive_kinds(kind: str, name: str) -> frozenset[str]:
    """The demonstrator kinds that are positives of verb or relation ``name``.

    Examples
    --------
    >>> sorted(positive_kinds("relation", "towards"))
    ['into', 'to', 'towards']
    """
    table = RELATION_ALSO if kind == "relation" else VERB_ALSO
    return frozenset({name}) | table.get(name, frozenset())


def labels_for(kind: str, name: str, example_kinds: list[str]) -> np.ndarray:
    """1 positive, 0 negative, -1 left out, for each example kind.

    Examples
    --------
    >>> labels_for("verb", "go", ["go", "meet", "follow", "go/stay"]).tolist()
    [1, -1, -1, 0]
    >>> labels_for("verb", "follow", ["follow", "follow~ahead", "meet~mirrored", "avoid"])
    array([ 1,  0, -1,  0])
    """
    positives = positive_kinds(kind, name)
    table = VERB_AMBIGUOUS if kind == "verb" else RELATION_AMBIGUOUS
    ambiguous = table.get(name, frozenset())
    only = VERB_NEGATIVES.get(name) if kind == "verb" else None

    def label(k: str) -> int:
        if "~" in k:  # a spoiled demonstration: a negative of its own verb only
            return 0 if k.split("~", 1)[0] == name else -1
        if k in positives:
            return 1
        if k in ambiguous or (only is not None and k not in only):
            return -1
        return 0

    return np.array([label(k) for k in example_kinds], dtype=np.int64)
