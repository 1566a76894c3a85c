"""Spelling: one-edit typo matches against the verb and relation lexicons, and relation names.

"folow" is one edit from "follow", "acorss" from "across": the parser reads them as those
words (with a note), and the CRF sees the match as a feature. Kept apart from the features
and the lexicon so that the lexicon's tables import nothing.
"""

from __future__ import annotations

from functools import lru_cache

from factorgraph_nl.language.lexicon import RELATION_NAMES, RELATIONS, VERB_NAMES

__all__ = ["fuzzy_relation", "fuzzy_verb", "normalise_relation"]


@lru_cache(maxsize=4096)
def _within_one_edit(word: str, target: str) -> bool:
    if abs(len(word) - len(target)) > 1 or word == target:
        return word == target
    if len(word) == len(target):
        diff = [i for i, (a, b) in enumerate(zip(word, target, strict=True)) if a != b]
        if len(diff) == 1:
            return True
        # one transposition of neighbours: "folow" is an edit, "flolow" a swap
        return (
            len(diff) == 2
            and diff[1] == diff[0] + 1
            and word[diff[0]] == target[diff[1]]
            and word[diff[1]] == target[diff[0]]
        )
    short, long_ = sorted((word, target), key=len)
    return any(long_[:i] + long_[i + 1 :] == short for i in range(len(long_)))


_SINGLE_VERBS = sorted({v for v in VERB_NAMES if " " not in v and len(v) >= 4})


@lru_cache(maxsize=4096)
def fuzzy_verb(word: str) -> str | None:
    """The known verb a misspelt word is one edit away from ("folow" -> "follow").

    Examples
    --------
    >>> fuzzy_verb("folow"), fuzzy_verb("escrot"), fuzzy_verb("table")
    ('follow', 'escort', None)
    """
    w = word.lower()
    if len(w) < 4 or not w.isalpha():
        return None
    for verb in _SINGLE_VERBS:
        if _within_one_edit(w, verb):
            return verb
    return None


_LONG_RELATIONS = sorted({r for r in RELATIONS if " " not in r and len(r) >= 5})


@lru_cache(maxsize=4096)
def fuzzy_relation(word: str) -> str | None:
    """The one-word relation a misspelt word is one edit away from ("acorss" -> "across").

    Examples
    --------
    >>> fuzzy_relation("acorss"), fuzzy_relation("towrads"), fuzzy_relation("kitchen")
    ('across', 'towards', None)
    """
    w = word.lower()
    if len(w) < 5 or not w.isalpha() or w in _LONG_RELATIONS:
        return None
    for relation in _LONG_RELATIONS:
        if _within_one_edit(w, relation):
            return relation
    return None


def normalise_relation(phrase: str) -> str:
    """Return the normalised relation name of a relation phrase.

    Examples
    --------
    >>> normalise_relation("Toward")
    'towards'
    >>> normalise_relation("on the left of")
    'to the left of'
    >>> normalise_relation("down"), normalise_relation("acorss")
    ('down', 'across')
    """
    key = " ".join(phrase.lower().split())
    if key not in RELATION_NAMES and key not in RELATIONS:
        words = [fuzzy_relation(w) or w for w in key.split()]
        key = " ".join(words)
    return RELATION_NAMES.get(key, key)
