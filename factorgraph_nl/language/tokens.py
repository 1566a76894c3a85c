"""Tokens with character spans, and a small rule-based lemmatiser.

No NLTK or spaCy data can be fetched, so lemmas come from an irregular table plus
suffix rules; they only need to be right for verbs at the start of a clause.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["Token", "lemmatise", "tokenise"]

# Room numbers ("32-331", "room 2.14") and contractions stay one token; any other
# non-space, non-word character is a token of its own.
_TOKEN = re.compile(
    r"(?:Mr|Mrs|Ms|Dr|Prof|St|Sr|Jr|Mt)\.(?=\s)"  # a title keeps its period: "Dr. Lee"
    r"|\d+(?:[-.]\d+)*[a-zA-Z]?|\w+(?:['’]\w+)*(?:-\w+)*|[^\w\s]",
    re.UNICODE,
)


@dataclass(frozen=True)
class Token:
    """One token of a command: its text and character span.

    Examples
    --------
    >>> Token("go", 0, 2).lower
    'go'
    """

    text: str
    start: int
    end: int

    @property
    def lower(self) -> str:
        """The token in lower case.

        Examples
        --------
        >>> Token("Kitchen", 7, 14).lower
        'kitchen'
        """
        return self.text.lower()


def tokenise(text: str) -> list[Token]:
    """Split a command into tokens that keep their character spans.

    Examples
    --------
    >>> [t.text for t in tokenise("Go to 32-331, then meet Dr. Lee's boss.")]
    ['Go', 'to', '32-331', ',', 'then', 'meet', 'Dr.', "Lee's", 'boss', '.']
    """
    return [Token(m.group(), m.start(), m.end()) for m in _TOKEN.finditer(text)]


_IRREGULAR = {
    "went": "go",
    "gone": "go",
    "goes": "go",
    "going": "go",
    "came": "come",
    "brought": "bring",
    "took": "take",
    "taken": "take",
    "led": "lead",
    "met": "meet",
    "ran": "run",
    "drove": "drive",
    "driven": "drive",
    "found": "find",
    "caught": "catch",
    "kept": "keep",
    "stood": "stand",
    "got": "get",
    "gotten": "get",
    "left": "leave",
    "held": "hold",
    "sat": "sit",
    "saw": "see",
    "seen": "see",
    "made": "make",
    "put": "put",
    "is": "be",
    "are": "be",
    "was": "be",
    "were": "be",
    "am": "be",
    "been": "be",
    "told": "tell",
    "said": "say",
    "fled": "flee",
    "steered": "steer",
    "heading": "head",
    "headed": "head",
    "leading": "lead",
}
# Words ending in -s / -ed / -ing that are lemmas themselves.
_KEEP = {
    "bus",
    "pass",
    "press",
    "cross",
    "access",
    "bring",
    "sing",
    "thing",
    "ring",
    "wing",
    "bed",
    "need",
    "feed",
    "speed",
    "proceed",
    "red",
    "shed",
    "this",
    "his",
    "is",
    "us",
    "always",
    "towards",
    "upstairs",
    "downstairs",
    "afterwards",
    "chess",
    "across",
}
_VOWELS = set("aeiou")


def lemmatise(word: str) -> str:
    """Return the lemma of an English verb form (lower case).

    Suffix rules propose candidates (``moving`` -> mov, move; ``stopped`` -> stopp, stop);
    a candidate that is a known verb wins, otherwise a spelling heuristic decides.

    Examples
    --------
    >>> [lemmatise(w) for w in ["Escorting", "followed", "goes", "brought", "moving", "stops"]]
    ['escort', 'follow', 'go', 'bring', 'move', 'stop']
    """
    from factorgraph_nl.language.lexicon import KNOWN_VERBS

    w = word.lower().replace("’", "'")
    if w in _IRREGULAR:
        return _IRREGULAR[w]
    if w in _KEEP or w in KNOWN_VERBS or len(w) <= 3:
        return w
    candidates: list[str] = []
    for suffix in ("ing", "ed", "es", "s"):
        if w.endswith(suffix) and len(w) - len(suffix) >= 2:
            stem = w[: -len(suffix)]
            candidates += [stem, stem + "e"]
            if stem[-1] == stem[-2]:
                candidates.append(stem[:-1])
            if stem.endswith("i"):
                candidates.append(stem[:-1] + "y")
            break
    for candidate in candidates:
        if candidate in KNOWN_VERBS:
            return candidate
    if not candidates:
        return w
    stem = candidates[0]
    if stem[-1] == stem[-2] and stem[-1] not in "lsz":
        return stem[:-1]  # stopped -> stop
    if stem.endswith("i"):
        return stem[:-1] + "y"  # carried -> carry
    if w.endswith("es") and not w.endswith(("ches", "shes", "sses", "xes", "oes")):
        return w[:-1]  # escapes -> escape
    return stem
