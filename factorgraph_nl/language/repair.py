"""Deterministic fixes to the CRF's tags for phrasings it was never trained on.

The CRF tags well what it has seen; route directions and hurried speech have shapes it has
not: bare noun phrases ("turn left at corridor"), informal spellings ("walk thru glass
doors", "go 2 the kitchen"), a place list after a joiner ("then the study"), and nouns it
reads as verbs ("to exit", "gate 9"). Each rule below looks only at the tokens and tags,
never at a world, and changes a tag only where the tag sequence has no other reading.

Quotes and brackets around a name are blanked out before tagging (:func:`blank_quotes`),
so ``Go to the “kitchen”`` is tagged as ``Go to the kitchen``.
"""

from __future__ import annotations

import re

from factorgraph_nl.language.lexicon import KNOWN_VERBS, PERSON_WORDS, PLACE_WORDS, VERB_NAMES
from factorgraph_nl.language.tokens import Token, lemmatise

__all__ = ["blank_quotes", "repair_tags"]

_QUOTES = '"“”„«»‹›()[]{}<>'
# ' and ’ are quotes only when they open a word and a matching one closes a later word;
# otherwise they are apostrophes ("Lee's", "the nurses' station").
_SINGLE = re.compile(r"(?<![\w'’])(['‘’])(?=\w)(.*?)(?<=[\w.!?])(['’])(?![\w'’])")


def blank_quotes(text: str) -> str:
    """The text with quote and bracket characters replaced by spaces (same length).

    Examples
    --------
    >>> blank_quotes('Go to the “kitchen”.')
    'Go to the  kitchen .'
    >>> blank_quotes("Meet 'Ana' at Lee's desk")
    "Meet  Ana  at Lee's desk"
    >>> blank_quotes("the nurses' station")
    "the nurses' station"
    """
    out = "".join(" " if ch in _QUOTES else ch for ch in text)
    return _SINGLE.sub(lambda m: " " + m.group(2) + " ", out)


def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


_SPELLINGS = _words("thru thro thrugh throught")
_DETERMINERS = _words("the a an this that these those my your his her our their")
_JOINERS = _words("and then next finally after afterwards also , ;")
# Relations that head a bare place phrase ("at corridor", "past mailboxes", "for Lin").
_HEADS = _words(
    "at past through thru by near for into to toward towards across along around behind "
    "beside from down up"
)
# Relation words that are never verbs; tagged V at the start of a route direction.
_NEVER_VERBS = _words("through thru past at by near into toward towards across along behind")
_TIME = _words(
    "noon midnight pm am o'clock minute minutes hour hours second seconds morning "
    "afternoon evening night moment while bit sec one two three four five six seven "
    "eight nine ten fifteen twenty thirty"
)
_STOP = _words(
    "you i we he she they it when if once while until before because and then so please "
    "not thank first last sure"
)
_CLOCK = re.compile(r"\d\s*[ap]\.?\s*m\b|\d:\d\d", re.IGNORECASE)
_TAIL_FILLERS = _words("plz pls please now thanks thx asap")
_APPEARANCE_VERBS = _words("wearing carrying holding pushing with")


def _nounish(token: Token) -> bool:
    low = token.lower
    return (
        low in PLACE_WORDS
        or low.rstrip("s") in PLACE_WORDS
        or low in PERSON_WORDS
        or any(ch.isdigit() for ch in low)
        # a capitalised word is a name, unless the whole word shouts ("ROSA", "THANK")
        or (token.text[:1].isupper() and token.text.isalpha() and not token.text.isupper())
    )


def _np_end(tokens: list[Token], tags: list[str], start: int) -> int:
    """One past the last token of an untagged noun phrase starting at ``start`` (or start)."""
    end = start
    while (
        end < len(tokens)
        and tags[end] == "O"
        and any(ch.isalnum() for ch in tokens[end].text)
        and tokens[end].lower not in _STOP
        and (end == start or tokens[end].lower not in _JOINERS)
    ):
        end += 1
    phrase = tokens[start:end]
    if not phrase or any(t.lower in _TIME for t in phrase):
        return start
    if _CLOCK.search(" ".join(t.text for t in tokens[start : end + 1])):
        return start  # "at 3pm", "at 10:30": a time, not a place
    if phrase[0].lower in _DETERMINERS:
        return end if len(phrase) > 1 else start
    return end if any(_nounish(t) for t in phrase) else start


def _is_verb_word(token: Token) -> bool:
    low = token.lower
    return lemmatise(low) in KNOWN_VERBS or lemmatise(low) in VERB_NAMES or low in VERB_NAMES


def repair_tags(tokens: list[Token], tags: list[str]) -> list[str]:
    """Apply the rules of this module to a CRF tagging; return the new tags.

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> toks = tokenise("Turn left at corridor.")
    >>> repair_tags(toks, ["B-V", "B-R", "O", "O", "O"])
    ['B-V', 'B-R', 'B-R', 'B-L', 'O']
    >>> toks = tokenise("Walk thru glass doors")
    >>> repair_tags(toks, ["B-V", "B-L", "I-L", "I-L"])
    ['B-V', 'B-R', 'B-L', 'I-L']
    """
    tags = list(tags)
    n = len(tokens)
    low = [t.lower for t in tokens]
    for i in range(n):
        # informal relation spellings: "thru", and "2" between a verb and a noun phrase
        if low[i] in _SPELLINGS or (
            low[i] == "2"
            and i > 0
            and tags[i - 1].endswith("-V")
            and i + 1 < n
            and low[i + 1] in _DETERMINERS
        ):
            tags[i] = "B-R"
            if i + 1 < n and tags[i + 1] == "I-L":
                tags[i + 1] = "B-L"
        # a joiner or a relation word tagged as the verb
        if tags[i] == "B-V" and low[i] in _JOINERS - {","}:
            tags[i] = "O"
        if tags[i] == "B-V" and low[i] in _NEVER_VERBS and i + 1 < n:
            tags[i] = "B-R"
        # a noun tagged as a verb: right after a relation that follows a landmark
        # ("thru lobby to exit"), or before a number ("then gate 9")
        if tags[i] == "B-V" and i >= 2 and low[i - 1] in _HEADS and tags[i - 2].endswith("-L"):
            tags[i - 1], tags[i] = "B-R", "B-L"
        if (
            tags[i] == "B-V"
            and not _is_verb_word(tokens[i])
            and i + 1 < n
            and tags[i + 1] == "B-L"
            and any(ch.isdigit() for ch in low[i + 1])
        ):
            tags[i], tags[i + 1] = "B-L", "I-L"
    i = 0
    while i < n:
        if tags[i] != "O":
            i += 1
            continue
        # a relation with an untagged place after it: "at corridor", "past mailboxes"
        if low[i] in _HEADS:
            end = _np_end(tokens, tags, i + 1)
            if end > i + 1:
                tags[i] = "B-R"
                tags[i + 1 : end] = ["B-L", *["I-L"] * (end - i - 2)]
                i = end
                continue
        # a bare place after a joiner that follows a landmark: "..., then the study"
        if low[i] in _JOINERS:
            j = i
            while j < n and tags[j] == "O" and (low[j] in _JOINERS or low[j] == "that"):
                j += 1
            before = next((tags[k] for k in range(i - 1, -1, -1) if tags[k] != "O"), "")
            end = _np_end(tokens, tags, j) if before.endswith("-L") else j
            if end > j and (end == n or tags[end] == "O" or not tags[end].endswith("-L")):
                tags[j:end] = ["B-L", *["I-L"] * (end - j - 1)]
                i = end
                continue
        i += 1
    for i in range(1, n):
        # "the person wearing | a yellow vest": what someone wears stays in the landmark
        if tags[i - 1].endswith("-L") and low[i - 1] in _APPEARANCE_VERBS and tags[i] == "O":
            end = _np_end(tokens, tags, i)
            tags[i:end] = ["I-L"] * (end - i)
    for i in range(n - 1, 0, -1):
        # "go to the bathroom plz": a trailing filler is not part of the landmark
        if tags[i] == "I-L" and low[i] in _TAIL_FILLERS and (i + 1 == n or tags[i + 1] == "O"):
            tags[i] = "O"
    return tags
