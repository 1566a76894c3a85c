"""Token features for the CRF chunker: the usual chunker features plus lexicon membership.

Changing what this module computes changes the model's input: bump
:data:`FEATURE_VERSION` so a model trained on other features is refused on load.
"""

from __future__ import annotations

from factorgraph_nl.language.lexicon import (
    MOTION_VERBS,
    MULTIWORD_VERBS,
    PERSON_WORDS,
    PLACE_WORDS,
    PRONOUNS,
    RELATIONS,
    VERB_NAMES,
)
from factorgraph_nl.language.spelling import fuzzy_relation, fuzzy_verb
from factorgraph_nl.language.tokens import Token, lemmatise

__all__ = [
    "FEATURE_VERSION",
    "command_features",
    "feature_fingerprint",
    "fuzzy_relation",
    "fuzzy_verb",
    "match_phrases",
]

FEATURE_VERSION = 4


def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


_HONORIFICS = _words("mr. mrs. ms. dr. prof. mr mrs ms dr prof sir madam miss")
_DETERMINERS = _words("the a an this that these those my your his her our their some")
_JOINERS = _words("then next and after once finally first afterwards later also")
_POLITE = _words("please could would can will you i want need like robot hey ok okay now kindly")
# Closed-class words (auxiliaries, subordinators, pronoun subjects, discourse words): a
# chunker's standard lexicon, telling the CRF where a noun phrase cannot go on.
_FUNCTION = {
    **dict.fromkeys(
        _words(
            "would could should can will may might must shall do does did be is are was were "
            "been being am have has had 'd 'll"
        ),
        "aux",
    ),
    **dict.fromkeys(
        _words("when once if while before until unless whenever as because since so"), "sub"
    ),
    **dict.fromkeys(
        _words(
            "i you he she we they it u you're i'm it's we're they're you'll i'll you've "
            "that's there's he's she's"
        ),
        "subj",
    ),
    **dict.fromkeys(
        _words(
            "thanks thank please sorry hello hi hey ok okay um uh er well yes no great nice good "
            "fine possible soon asap"
        ),
        "disc",
    ),
}


def feature_fingerprint() -> str:
    """SHA-256 of everything the features read besides the text: the feature version and
    the lexicons. The model sidecar stores it; a model trained on other lexicons is refused.

    Examples
    --------
    >>> len(feature_fingerprint())
    64
    """
    import hashlib
    import json

    from factorgraph_nl.language import lexicon

    tables = {
        "version": FEATURE_VERSION,
        "verbs": sorted(VERB_NAMES.items()),
        "motion": sorted(MOTION_VERBS),
        "relations": list(RELATIONS),
        "person": sorted(PERSON_WORDS),
        "place": sorted(PLACE_WORDS),
        "pronouns": sorted(PRONOUNS.items()),
        "known": sorted(lexicon.KNOWN_VERBS),
        "closed": [
            sorted(_DETERMINERS),
            sorted(_JOINERS),
            sorted(_POLITE),
            sorted(_FUNCTION.items()),
            sorted(_HONORIFICS),
        ],
    }
    return hashlib.sha256(json.dumps(tables, sort_keys=True).encode()).hexdigest()


def _shape(word: str) -> str:
    out = []
    for ch in word[:8]:
        kind = "X" if ch.isupper() else "x" if ch.isalpha() else "d" if ch.isdigit() else ch
        if not out or out[-1] != kind:
            out.append(kind)
    return "".join(out)


def match_phrases(lowers: list[str], phrases: tuple[str, ...]) -> list[int]:
    """Longest-first match of multi-word phrases: for each token, the length of the phrase
    that starts there (0 if none); tokens inside a phrase get a negative position.

    Examples
    --------
    >>> match_phrases(["go", "in", "front", "of", "her"], ("in front of", "in"))
    [0, 3, -1, -2, 0]
    """
    out = [0] * len(lowers)
    split = [p.split() for p in phrases]
    i = 0
    while i < len(lowers):
        for words in split:
            n = len(words)
            if lowers[i : i + n] == words:
                out[i] = n
                for k in range(1, n):
                    out[i + k] = -k
                i += n
                break
        else:
            i += 1
    return out


def _word_features(tok: Token, after_determiner: bool = False) -> dict[str, str]:
    w = tok.text
    low = tok.lower
    lemma = lemmatise(low) if low.isalpha() else low
    singular = lemma if low not in PERSON_WORDS else low
    feats = {
        "low": low,
        "lemma": lemma,
        "shape": _shape(w),
        "p2": low[:2],
        "p3": low[:3],
        "s2": low[-2:],
        "s3": low[-3:],
    }
    if w[:1].isupper():
        feats["title"] = "1"
    if any(ch.isdigit() for ch in w):
        feats["digit"] = "1"
    if not any(ch.isalnum() for ch in w):
        feats["punct"] = "1"
    if lemma in MOTION_VERBS or low in MOTION_VERBS:
        feats["lex"] = "verb"
    elif fuzzy_verb(low):
        feats["lex"] = "verb~"
    if low in PERSON_WORDS or singular in PERSON_WORDS or low.rstrip("s") in PERSON_WORDS:
        feats["person"] = "1"
    elif low in _HONORIFICS:
        feats["person"] = "title"
    if low in PLACE_WORDS or low.rstrip("s") in PLACE_WORDS:
        feats["place"] = "1"
    if low in PRONOUNS:
        feats["pron"] = PRONOUNS[low]
    if low in _DETERMINERS:
        feats["det"] = "1"
    if low in _JOINERS:
        feats["join"] = "1"
    if low in _POLITE:
        feats["polite"] = "1"
    if low in _FUNCTION:
        feats["func"] = _FUNCTION[low]
    elif low.endswith("ly") and len(low) > 4 and not after_determiner:
        feats["func"] = "adverb"  # "slowly", but not "the orderly"
    if "lex" not in feats and fuzzy_relation(low):
        feats["rel~"] = "1"
    return feats


def command_features(tokens: list[Token]) -> list[list[str]]:
    """CRFsuite attribute lists, one per token.

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> feats = command_features(tokenise("Go in front of Bob"))
    >>> "rel=B3" in feats[1], "lex=verb" in feats[0], "-1:low=go" in feats[1]
    (True, True, True)
    """
    lowers = [t.lower for t in tokens]
    words = [
        _word_features(t, i > 0 and lowers[i - 1] in _DETERMINERS) for i, t in enumerate(tokens)
    ]
    relation_at = match_phrases(lowers, RELATIONS)
    # multi-word verbs ("keep clear of"): B on the first word, I on the rest
    verb_at = [""] * len(tokens)
    for i in range(len(tokens)):
        if verb_at[i]:
            continue
        first = [words[i]["lemma"], *lowers[i + 1 : i + 6]]
        hit = match_phrases(first, MULTIWORD_VERBS)[0]
        if hit > 1:
            verb_at[i] = "B"
            for k in range(i + 1, i + hit):
                verb_at[k] = "I"
    out: list[list[str]] = []
    for i, feats in enumerate(words):
        row = ["bias", *(f"{k}={v}" for k, v in feats.items())]
        if relation_at[i] > 0:
            row.append(f"rel=B{relation_at[i]}")
        elif relation_at[i] < 0:
            row.append("rel=I")
        if verb_at[i]:
            row.append(f"mwverb={verb_at[i]}")
            if verb_at[i] == "I" and relation_at[i] != 0:
                row.append("mwverb+rel")
        # The start of a clause (after the start, a joiner, a comma, "please", "to"), and
        # what follows it: where a verb goes, whatever the verb is.
        before = words[i - 1] if i > 0 else None
        if (
            before is None
            or any(k in before for k in ("join", "punct", "polite"))
            or (before["low"] == "to")
        ):
            after = words[i + 1] if i + 1 < len(tokens) else None
            nxt = (
                "end"
                if after is None
                else "rel"
                if relation_at[i + 1] > 0
                else "det"
                if "det" in after
                else "pron"
                if "pron" in after
                else "title"
                if "title" in after
                else "punct"
                if "punct" in after
                else "other"
            )
            row += ["cstart", f"cstart|+1:{nxt}"]
        if i == 0:
            row.append("BOS")
        if i == len(tokens) - 1:
            row.append("EOS")
        for offset in (-2, -1, 1, 2):
            j = i + offset
            if 0 <= j < len(tokens):
                other = words[j]
                row.append(f"{offset}:low={other['low']}")
                for key in (
                    "lex",
                    "person",
                    "place",
                    "pron",
                    "det",
                    "join",
                    "punct",
                    "polite",
                    "func",
                ):
                    if key in other:
                        row.append(f"{offset}:{key}={other[key]}")
                if abs(offset) == 1 and relation_at[j]:
                    row.append(f"{offset}:rel={'B' if relation_at[j] > 0 else 'I'}")
                if abs(offset) == 1 and verb_at[j]:
                    row.append(f"{offset}:mwverb={verb_at[j]}")
            elif abs(offset) == 1:
                row.append(f"{offset}:{'BOS' if offset < 0 else 'EOS'}")
        if i > 0:
            row.append(f"-1|0:{words[i - 1]['low']}|{feats['low']}")
        if i + 1 < len(tokens):
            row.append(f"0|+1:{feats['low']}|{words[i + 1]['low']}")
        out.append(row)
    return out
