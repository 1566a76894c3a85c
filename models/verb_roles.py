"""What a verb does with its landmark, as the graph, the candidates and the controller ask it.

Some verbs need more than a score: a person the robot brings comes along once collected, a
person the robot avoids may chase it, a person the robot follows leaves a trail to drive.
These questions are asked of the verb family (:mod:`factorgraph_nl.models.registry`): the
built-in verb, a user alias of it, or a user family whose function sets the attribute
(``collects_landmark = True``, ``evades_landmark = True``).

Examples
--------
>>> collects_landmark("bring"), evades_landmark("avoid"), follows_landmark("follow")
(True, True, True)
"""

from __future__ import annotations

from typing import Any

from factorgraph_nl.models.registry import in_families, lookup, names

__all__ = [
    "COLLECTING_VERBS",
    "EVADING_VERBS",
    "FOLLOWING_VERBS",
    "collects_landmark",
    "evades_landmark",
    "follows_landmark",
    "modelled_verb",
]

#: Verbs whose landmark person is collected and comes along (bring).
COLLECTING_VERBS = frozenset({"bring"})
#: Verbs that keep away from their landmark (avoid).
EVADING_VERBS = frozenset({"avoid"})
#: Verbs that follow their landmark person (follow).
FOLLOWING_VERBS = frozenset({"follow"})


def _family_in(verb: str | None, known: frozenset[str], attribute: str) -> bool:
    # The verb, or the family it is an alias of, is one of ``known``, or a user family
    # whose function sets ``attribute``.
    if verb is None:
        return False
    if verb in known or in_families("verb", verb, known):
        return True
    try:
        family = lookup("verb", verb)
    except Exception:  # an unknown verb has no such landmark
        return False
    return bool(getattr(getattr(family, "function", None), attribute, False))


def collects_landmark(verb: str | None) -> bool:
    """True when the verb family ``verb`` collects its landmark (the robot fetches them).

    Examples
    --------
    >>> collects_landmark("bring"), collects_landmark("escort"), collects_landmark("follow")
    (True, True, False)
    """
    return _family_in(verb, COLLECTING_VERBS, "collects_landmark")


def evades_landmark(verb: str | None) -> bool:
    """True when the verb family ``verb`` keeps away from its landmark (``avoid``, its
    aliases, or a user family whose function has ``evades_landmark = True``).

    Examples
    --------
    >>> evades_landmark("avoid"), evades_landmark("meet")
    (True, False)
    """
    return _family_in(verb, EVADING_VERBS, "evades_landmark")


def follows_landmark(verb: str | None) -> bool:
    """True when the verb family ``verb`` is ``follow`` or an alias of it.

    Examples
    --------
    >>> follows_landmark("follow"), follows_landmark("meet"), follows_landmark(None)
    (True, False, False)
    """
    return in_families("verb", verb, FOLLOWING_VERBS)


def modelled_verb(sdc: Any) -> str | None:
    """The verb family an SDC's verb names, or None when it has no verb or no family.

    The lemma wins when a family is declared for it (a user's "approach" beats the
    parser's normalisation to "meet"); otherwise the normalised verb name.

    Examples
    --------
    >>> from factorgraph_nl.testing import sdc
    >>> modelled_verb(sdc("follow", None, "the person")), modelled_verb(sdc(None, "to", "kitchen"))
    ('follow', None)
    """
    found = [n for n in (sdc.verb_lemma, sdc.verb_name) if n]
    registered = set(names("verb"))
    for name in found:
        if name.lower() in registered:
            return name.lower()
    return None
