"""Spelling suggestions for names a command gets wrong: "go to the kitchn" -> kitchen.

The parser corrects verbs within one edit of a known verb; names of places, aliases,
objects and people get the same courtesy at the error: the message names the closest
valid names (edit distance, the article ignored) as a "did you mean".
"""

from __future__ import annotations

import re
from collections.abc import Iterable

__all__ = ["did_you_mean", "edit_distance", "suggestion_text"]


def edit_distance(a: str, b: str) -> int:
    """Levenshtein distance with adjacent transpositions counted as one edit.

    Examples
    --------
    >>> edit_distance("kitchn", "kitchen"), edit_distance("lobyb", "lobby")
    (1, 1)
    >>> edit_distance("lab", "library")
    5
    """
    if a == b:
        return 0
    previous2: list[int] | None = None
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, start=1):
        current = [i, *([0] * len(b))]
        for j, cb in enumerate(b, start=1):
            cost = ca != cb
            current[j] = min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost)
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb and previous2 is not None:
                current[j] = min(current[j], previous2[j - 2] + 1)
        previous2, previous = previous, current
    return previous[-1]


def _plain(text: str) -> str:
    # as places compare names: lower case, single spaces, no leading article
    words = re.sub(r"\s+", " ", str(text).strip().lower())
    return re.sub(r"^(the|a|an) ", "", words)


def did_you_mean(phrase: str, names: Iterable[str], *, limit: int = 3) -> list[str]:
    """The valid names closest to ``phrase``, best first (empty when none is close).

    A name is close when it is within one edit per four letters of the shorter of the
    two (at least one edit).

    Examples
    --------
    >>> did_you_mean("the kitchn", ["kitchen", "lounge", "kitchenette"])
    ['kitchen']
    >>> did_you_mean("the zoo", ["kitchen", "lounge"])
    []
    >>> did_you_mean("Bobb", ["bob", "rob", "alice"])
    ['bob']
    """
    wanted = _plain(phrase)
    if not wanted:
        return []
    scored: list[tuple[int, str]] = []
    for name in dict.fromkeys(names):
        plain = _plain(name)
        if not plain or plain == wanted:
            continue
        limit_edits = max(1, min(len(wanted), len(plain)) // 4)
        distance = edit_distance(wanted, plain)
        if distance <= limit_edits:
            scored.append((distance, name))
    scored.sort(key=lambda pair: (pair[0], pair[1]))
    return [name for _, name in scored[:limit]]


def suggestion_text(phrase: str, names: Iterable[str]) -> str:
    """``"did you mean 'kitchen'? "`` (with the trailing space), or ``""`` when nothing is close.

    Examples
    --------
    >>> suggestion_text("kitchn", ["kitchen", "lounge"])
    "did you mean 'kitchen'? "
    >>> suggestion_text("zoo", ["kitchen"])
    ''
    """
    close = did_you_mean(phrase, names)
    if not close:
        return ""
    return "did you mean " + " or ".join(repr(n) for n in close) + "? "
