"""``parse_command``: text -> SDCs, with one-line errors for input it cannot read."""

from __future__ import annotations

import unicodedata
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from factorgraph_nl.errors import LanguageError
from factorgraph_nl.language.conditions import attach_conditions, cut_conditions
from factorgraph_nl.language.features import command_features
from factorgraph_nl.language.lexicon import (
    KNOWN_VERBS,
    PERSON_WORDS,
    PLACE_WORDS,
    PRONOUNS,
    RELATIONS,
    VERB_NAMES,
)
from factorgraph_nl.language.model import load_tagger
from factorgraph_nl.language.repair import blank_quotes, repair_tags
from factorgraph_nl.language.routes import route_sdcs
from factorgraph_nl.language.segment import build_sdcs
from factorgraph_nl.language.spelling import fuzzy_relation, fuzzy_verb
from factorgraph_nl.language.tokens import Token, lemmatise, tokenise
from factorgraph_nl.sdc import SDC, Phrase

__all__ = ["MAX_COMMAND_CHARS", "ParseResult", "parse_command", "tag_command"]

#: Longer input is refused: no spoken command is this long, and a paragraph of text
#: would be parsed into dozens of meaningless SDCs.
MAX_COMMAND_CHARS = 2000


def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


# Function words of other European languages that are not English words.
_FOREIGN = _words(
    "la el los las il gli les der das und bitte por favor para della del zur zum nach een "
    "het naar du des et y à ich sie vous usted favore prego nella dans avec mit auf"
)
_FIX = "give an English command with a verb, like 'go to the kitchen'"
# Words that carry no SDC field but are understood (politeness, joiners, fillers).
_FILLER = _words(
    "please could would can will you i i'd want need like robot hey ok okay now kindly "
    "then next and after that first once there finally afterwards later also when so the "
    "a an to be able go for me us let let's it's is are do just quickly slowly fast "
    "carefully immediately right away again too as well soon possible if mind would you "
    "thanks thank sir madam hello hi um uh well alright all your my yourself until get "
    "while wait before this that there's here continue keep don't dont not never but i'm"
)


@dataclass(frozen=True)
class ParseResult:
    """A command, its SDCs, and the words the extractor did not understand.

    Examples
    --------
    >>> result = parse_command("Go to the restroom, and then follow the person.")
    >>> result.to_json()["sdcs"][1]
    {'figure': 'you', 'verb': 'follow', 'relation': None, 'landmark': 'the person'}
    >>> result.unknown_words
    ()
    """

    command: str
    sdcs: tuple[SDC, ...]
    unknown_words: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        """The ``fgnl parse --json`` form: ``{"command": str, "sdcs": [sdc.to_json(), ...]}``.

        Examples
        --------
        >>> from factorgraph_nl.testing import sdc
        >>> ParseResult("go to the kitchen", (sdc("go", "to", "the kitchen"),)).to_json()
        {'command': 'go to the kitchen',
         'sdcs': [{'figure': 'you', 'verb': 'go', 'relation': 'to', 'landmark': 'the kitchen'}]}
        """
        return {"command": self.command, "sdcs": [sdc.to_json() for sdc in self.sdcs]}


def _check_text(text: object) -> str:
    if not isinstance(text, str):
        raise LanguageError("command must be text", value=repr(text), fix=_FIX)
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        raise LanguageError("command is not valid Unicode text", fix=_FIX) from None
    if not text.strip():
        raise LanguageError("empty command", fix=_FIX)
    if len(text) > MAX_COMMAND_CHARS:
        raise LanguageError(
            f"command too long ({len(text)} characters; at most {MAX_COMMAND_CHARS})",
            fix="split the text into separate commands",
        )
    return text


def _is_word(token: Token) -> bool:
    return any(ch.isalnum() for ch in token.text)


def tag_command(text: str, model_dir: str | Path | None = None) -> tuple[list[Token], list[str]]:
    """Tokens and their CRF tags (no checks, no segmentation).

    Examples
    --------
    >>> tokens, tags = tag_command("Follow Tom")
    >>> tags
    ['B-V', 'B-L']
    """
    tokens = tokenise(text)
    return tokens, load_tagger(model_dir).tag(command_features(tokens))


def _understood(word: str, vocabulary: frozenset[str]) -> bool:
    low = word.lower()
    return (
        low in vocabulary
        or low in _FILLER
        or low in PERSON_WORDS
        or low in PLACE_WORDS
        or low in PRONOUNS
        or low in KNOWN_VERBS
        or lemmatise(low) in KNOWN_VERBS
        or lemmatise(low) in VERB_NAMES
        or fuzzy_relation(low) is not None
        or any(low in r.split() for r in RELATIONS)
        or any(ch.isdigit() for ch in low)
    )


def _unquoted(sdc: SDC) -> SDC:
    # A phrase read from the blanked text: its words without the quotes, same span.
    def tidy(phrase: Phrase | None) -> Phrase | None:
        if phrase is None:
            return None
        return Phrase(" ".join(phrase.text.split()), phrase.start, phrase.end)

    return replace(
        sdc,
        figure=tidy(sdc.figure),
        verb=tidy(sdc.verb),
        relation=tidy(sdc.relation),
        landmark=tidy(sdc.landmark),
    )


def parse_command(text: str, *, model_dir: str | Path | None = None) -> ParseResult:
    """Turn a command into a sequence of SDCs (the paper's Sec. 3, Fig. 2).

    Parameters
    ----------
    text : str
        The command as written or transcribed.
    model_dir : path, optional
        A folder holding another trained model (default: the shipped one).

    Raises
    ------
    LanguageError
        On empty text, only punctuation, text with no verb, text whose verb and most
        words are unknown (another language), or text over :data:`MAX_COMMAND_CHARS`
        characters.

    Examples
    --------
    >>> [s.to_json() for s in parse_command("Meet the person at the kitchen").sdcs]
    ... # doctest: +NORMALIZE_WHITESPACE
    [{'figure': 'you', 'verb': 'meet', 'relation': None, 'landmark': 'the person'},
     {'figure': 'you', 'verb': None, 'relation': 'at', 'landmark': 'the kitchen'}]
    >>> result = parse_command("Escort the visitor to the lobby, then bring her back")
    >>> result.sdcs[2].landmark_refers_to
    'the visitor'
    >>> parse_command("?!")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.LanguageError: command has no words '?!'; fix: ...
    """
    text = unicodedata.normalize("NFC", _check_text(text))
    # Quotes and brackets are blanked (same length, so every span stays put) before tagging.
    plain = blank_quotes(text)
    # Conditions ("until Tom arrives") are parsed by rule and blanked before tagging.
    plain, conditions = cut_conditions(plain)
    tokens, tags = tag_command(plain, model_dir)
    words = [t for t in tokens if _is_word(t)]
    if not words:
        raise LanguageError("command has no words", value=text, fix=_FIX)
    vocabulary = load_tagger(model_dir).vocabulary
    tags = repair_tags(tokens, tags)
    sdcs = route_sdcs(plain, build_sdcs(plain, tokens, tags))
    if plain != text:
        sdcs = tuple(_unquoted(s) for s in sdcs)
    if conditions:
        sdcs = attach_conditions(sdcs, conditions)
    # Words of a verb phrase read as a modelled verb ("keep your distance from") are understood.
    phrases = [(s.verb.start, s.verb.end) for s in sdcs if s.verb is not None and s.verb_modelled]
    unknown = tuple(
        dict.fromkeys(
            t.lower
            for t, tag in zip(tokens, tags, strict=True)
            if _is_word(t)
            and not _understood(t.text, vocabulary)
            and (tag == "O" or tag.endswith("-V"))
            and not any(a <= t.start < b for a, b in phrases)
        )
    )
    verbs = [s for s in sdcs if s.verb is not None]
    if not verbs:
        raise LanguageError("no verb found in command", value=text, fix=_FIX)
    known = [t for t in words if _understood(t.text, vocabulary) or fuzzy_verb(t.text)]
    verb_known = any(
        _understood(s.verb.text.split()[0], vocabulary) or fuzzy_verb(s.verb.text.split()[0])
        for s in verbs
    )
    # Most other languages have no verb the tagger trusts; those that do ("ve a la cocina")
    # have an unknown verb, mostly unknown words, and often a foreign function word.
    foreign = any(t.lower in _FOREIGN for t in words)
    if not verb_known and (
        4 * len(known) < len(words) or (foreign and 2 * len(known) < len(words))
    ):
        raise LanguageError(
            "command not understood (is it English?); unknown words",
            value=", ".join(unknown) or text,
            fix=_FIX,
        )
    return ParseResult(command=text, sdcs=sdcs, unknown_words=unknown)
