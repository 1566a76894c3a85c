"""The SDC corpus format: one command per line, fields marked inline in brackets.

    [V Follow] [L the nurse] [R to] [L the kitchen].

Removing the markup gives the command exactly as written. The bracket letters are F
(figure), V (verb), R (relation) and L (landmark); unbracketed words are outside every
field. SDC boundaries are not marked: they follow from the fields by the rules of
:mod:`factorgraph_nl.language.segment`. Lines starting with ``#`` are comments; a
``#@ key=value`` comment sets a tag (``family``, ``source``) for the lines after it.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from factorgraph_nl.errors import LanguageError
from factorgraph_nl.language.tokens import Token, tokenise

__all__ = ["AnnotatedCommand", "format_annotated", "parse_annotated", "read_corpus"]

_FIELD = re.compile(r"\[([FVRL]) ([^\[\]]+?)\]")


@dataclass(frozen=True)
class AnnotatedCommand:
    """A corpus line: the plain command, its tokens and gold BIO tags.

    Examples
    --------
    >>> cmd = parse_annotated("[V Go] [R to] [L the kitchen].")
    >>> cmd.text, cmd.tags
    ('Go to the kitchen.', ('B-V', 'B-R', 'B-L', 'I-L', 'O'))
    """

    text: str
    tokens: tuple[Token, ...]
    tags: tuple[str, ...]
    source: str = ""
    family: str = ""


def parse_annotated(line: str, *, source: str = "", family: str = "") -> AnnotatedCommand:
    """Read one annotated line.

    Examples
    --------
    >>> parse_annotated("[V Meet] [L me] [R at] [L 32-331]").tags
    ('B-V', 'B-L', 'B-R', 'B-L')
    >>> parse_annotated("[V go] [R to the")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.LanguageError: unbalanced brackets in corpus line ...
    """
    pieces: list[str] = []
    fields: list[tuple[str, int, int]] = []
    pos = 0
    length = 0
    for match in _FIELD.finditer(line):
        pieces.append(line[pos : match.start()])
        length += match.start() - pos
        content = match.group(2)
        fields.append((match.group(1), length, length + len(content)))
        pieces.append(content)
        length += len(content)
        pos = match.end()
    pieces.append(line[pos:])
    text = "".join(pieces)
    fix = "write each field as [X words] with X one of F, V, R, L"
    if "[" in text or "]" in text:
        raise LanguageError("unbalanced brackets in corpus line", value=line, fix=fix)
    tokens = tokenise(text)
    tags = ["O"] * len(tokens)
    for field, start, end in fields:
        inside = [i for i, t in enumerate(tokens) if t.start >= start and t.end <= end]
        cut = [i for i, t in enumerate(tokens) if t.start < end and t.end > start]
        if not inside or inside != cut:
            raise LanguageError("field does not cover whole tokens", value=line, fix=fix)
        for k, i in enumerate(inside):
            tags[i] = ("B-" if k == 0 else "I-") + field
    return AnnotatedCommand(text, tuple(tokens), tuple(tags), source, family)


def format_annotated(text: str, tokens: Iterable[Token], tags: Iterable[str]) -> str:
    """Write tokens and BIO tags back as an annotated line (the inverse of parsing).

    Examples
    --------
    >>> cmd = parse_annotated("Please [V follow] [L Tom] [R into] [L room 214]!")
    >>> format_annotated(cmd.text, cmd.tokens, cmd.tags)
    'Please [V follow] [L Tom] [R into] [L room 214]!'
    """
    from factorgraph_nl.language.segment import spans_from_tags

    tokens = list(tokens)
    out, pos = [], 0
    for field, a, b in spans_from_tags(list(tags)):
        start, end = tokens[a].start, tokens[b - 1].end
        out.append(text[pos:start] + f"[{field} {text[start:end]}]")
        pos = end
    out.append(text[pos:])
    return "".join(out)


def read_corpus(path: str | Path) -> Iterator[AnnotatedCommand]:
    """Yield the annotated commands of a corpus file, in file order.

    Examples
    --------
    >>> from factorgraph_nl.language.model import default_model_dir
    >>> first = next(read_corpus(default_model_dir() / "corpus" / "handwritten_train.txt"))
    >>> bool(first.text)
    True
    """
    tags = {"family": "", "source": ""}
    path = Path(path)
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        line = raw.rstrip()
        if line.startswith("#@"):
            for item in line[2:].split():
                key, _, value = item.partition("=")
                tags[key] = value
            continue
        if not line.strip() or line.startswith("#"):
            continue
        try:
            yield parse_annotated(
                line, source=tags["source"] or f"{path.name}:{number}", family=tags["family"]
            )
        except LanguageError as err:
            raise LanguageError(
                err.what, value=err.value, fix=err.fix, source=f"{path}:{number}"
            ) from None
