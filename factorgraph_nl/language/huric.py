"""HuRIC 2.1 (Apache-2.0) commands: reading the .hrc XML, conversion to SDC annotation,
and the verb+landmark agreement measure.

Conversion (documented in docs/language.md): the frame's lexical unit is the verb (V);
Agent, and the Theme of Motion (the mover), are the figure (F); an argument element
(Theme of Bringing/Taking, Cotheme, Goal, Path, Source, Area, Direction, Ground, ...) is
split at its spatial prepositions into relation (R) and landmark (L) fields, keeping
"with"/"of" modifiers inside the landmark; Manner, Speed, Purpose, Distance and the
like stay outside every field. Commands with only descriptive frames (Being_located,
Being_in_category) are not converted.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from factorgraph_nl.language.corpus import format_annotated
from factorgraph_nl.language.features import match_phrases
from factorgraph_nl.language.tokens import Token, tokenise

__all__ = [
    "HELD_OUT_SUBSETS",
    "MAPPED_FRAMES",
    "HuricCommand",
    "agreement",
    "read_huric",
    "to_annotated",
]

#: Subsets never trained on: the agreement measure runs on them.
HELD_OUT_SUBSETS = ("Robocup", "Rockin2")
#: HuRIC frame -> the modelled verb it maps to, and the element(s) that give the landmark.
MAPPED_FRAMES: dict[str, tuple[str, tuple[str, ...]]] = {
    "Motion": ("go", ("Goal", "Path", "Area", "Direction")),
    "Cotheme": ("follow", ("Cotheme",)),
    "Bringing": ("bring", ("Theme",)),
    "Taking": ("bring", ("Theme",)),
}
_DESCRIPTIVE = {"Being_located", "Being_in_category"}
_FIGURE = {"Agent", "Inspector", "Cognizer"}
_OUTSIDE = {
    "Manner",
    "Speed",
    "Purpose",
    "Distance",
    "Angle",
    "Desired_state",
    "Degree",
    "Reason",
    "Operational_state",
    "Time",
    "Frequency",
    "Duration",
}
# Prepositions that split an argument into relation + landmark (not "with", "of").
_SPLIT = tuple(
    sorted(
        [
            "to",
            "into",
            "in",
            "at",
            "on",
            "near",
            "next to",
            "behind",
            "in front of",
            "under",
            "by",
            "beside",
            "from",
            "inside",
            "onto",
            "over",
            "between",
            "towards",
            "toward",
            "through",
            "past",
            "along",
            "across",
            "around",
            "close to",
            "to the left of",
            "to the right of",
            "on the left of",
            "on the right of",
            "on top of",
            "out of",
            "away from",
            "outside",
            "near to",
            "far from",
            "down",
            "up",
            "for",
        ],
        key=lambda r: (-len(r.split()), r),
    )
)
_DIRECTION_WORDS = {
    "forward",
    "forwards",
    "backward",
    "backwards",
    "back",
    "left",
    "right",
    "straight",
    "ahead",
    "around",
    "away",
    "up",
    "down",
}


@dataclass(frozen=True)
class Frame:
    """One HuRIC frame: name, lexical-unit token indices, elements (type, indices, head).

    Examples
    --------
    "go to the kitchen": the Motion frame's lexical unit is token 0 and its Goal spans
    tokens 1-3 with head token 3.

    >>> frame = Frame("Motion", (0,), (("Goal", (1, 2, 3), 3),))
    >>> frame.name, MAPPED_FRAMES[frame.name][0]
    ('Motion', 'go')
    """

    name: str
    lexical_unit: tuple[int, ...]
    elements: tuple[tuple[str, tuple[int, ...], int], ...]


@dataclass(frozen=True)
class HuricCommand:
    """One English HuRIC command with its tokens (character spans) and frames.

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> sentence = "go to the kitchen"
    >>> cmd = HuricCommand("demo", "Robocup", sentence, tuple(tokenise(sentence)),
    ...     (Frame("Motion", (0,), (("Goal", (1, 2, 3), 3),)),))
    >>> [t.text for t in cmd.tokens], cmd.subset in HELD_OUT_SUBSETS
    (['go', 'to', 'the', 'kitchen'], True)
    >>> to_annotated(cmd)
    '[V go] [R to] [L the kitchen]'
    """

    example_id: str
    subset: str
    sentence: str
    tokens: tuple[Token, ...]
    frames: tuple[Frame, ...]


def read_huric(root: str | Path) -> list[HuricCommand]:
    """Read every English command under ``root`` (the folder holding ``en/``), sorted.

    Examples
    --------
    >>> from pathlib import Path
    >>> root = Path(__file__).parents[3] / "shared" / "data" / "huric"
    >>> commands = read_huric(root) if root.exists() else []
    >>> len(commands) in (0, 656)
    True
    """
    out: list[HuricCommand] = []
    for path in sorted(Path(root, "en").glob("*/*.hrc")):
        tree = ET.parse(path).getroot()
        for command in tree.iter("command"):
            parsed = _read_command(command, tree.get("id", path.stem), path.parent.name)
            if parsed is not None:
                out.append(parsed)
    return out


def _read_command(node: Any, example_id: str, subset: str) -> HuricCommand | None:
    sentence = (node.findtext("sentence") or "").strip()
    ids: dict[str, int] = {}
    tokens: list[Token] = []
    pos = 0
    for tok in node.find("tokens") or []:
        surface = tok.get("surface", "")
        start = sentence.find(surface, pos)
        if start < 0:
            return None
        tokens.append(Token(surface, start, start + len(surface)))
        ids[tok.get("id", "")] = len(tokens) - 1
        pos = start + len(surface)
    frames = []
    for frame in node.findall("semantics/frames/frame"):
        lu = tuple(
            ids[t.get("id")] for t in frame.findall("lexicalUnit/token") if t.get("id") in ids
        )
        elements = []
        for fe in frame.findall("frameElements/frameElement"):
            kind = fe.get("type") or fe.findtext("type") or ""
            members = tuple(ids[t.get("id")] for t in fe.findall("token") if t.get("id") in ids)
            head = fe.get("semanticHead")
            head_index = (
                ids.get(head, members[-1] if members else -1)
                if head
                else (members[-1] if members else -1)
            )
            if members:
                elements.append((kind, members, head_index))
        frames.append(Frame(frame.get("name", ""), lu, tuple(elements)))
    return HuricCommand(example_id, subset, sentence, tuple(tokens), tuple(frames))


def _argument_tags(lowers: list[str]) -> list[str]:
    """R/L tags for an argument span split at its spatial prepositions."""
    if len(lowers) == 1 and lowers[0] in _DIRECTION_WORDS:
        return ["B-R"]
    at = match_phrases(lowers, _SPLIT)
    tags: list[str] = []
    for i, n in enumerate(at):
        if n > 0 and i + n < len(lowers):
            tags.append("B-R")
        elif n < 0 and tags and tags[-1].endswith("-R"):
            tags.append("I-R")
        elif (tags and tags[-1].endswith(("-L", "-R")) and tags[-1] != "B-R") or (
            tags and tags[-1] == "I-R"
        ):
            tags.append("I-L" if tags[-1].endswith("-L") else "B-L")
        elif tags and tags[-1] == "B-R":
            tags.append("B-L")
        else:
            tags.append("B-L")
    return tags


def to_annotated(command: HuricCommand) -> str | None:
    """The command as an annotated corpus line, or ``None`` if its frames do not map.

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> toks = tuple(tokenise("follow me to the kitchen"))
    >>> cmd = HuricCommand("x", "s", "follow me to the kitchen", toks,
    ...     (Frame("Cotheme", (0,), (("Cotheme", (1,), 1), ("Goal", (2, 3, 4), 4))),))
    >>> to_annotated(cmd)
    '[V follow] [L me] [R to] [L the kitchen]'
    """
    names = {f.name for f in command.frames}
    if not names or names <= _DESCRIPTIVE or names & _DESCRIPTIVE:
        return None
    tags = ["O"] * len(command.tokens)
    lowers = [t.lower for t in command.tokens]
    for frame in command.frames:
        for k, i in enumerate(frame.lexical_unit):
            tags[i] = "B-V" if k == 0 else "I-V"
    for frame in command.frames:
        for kind, members, _head in frame.elements:
            if any(tags[i] != "O" for i in members) or kind in _OUTSIDE:
                continue
            span = list(members)
            if span != list(range(span[0], span[-1] + 1)):
                continue
            if kind in _FIGURE or (kind == "Theme" and frame.name == "Motion"):
                new = ["B-F"] + ["I-F"] * (len(span) - 1)
            else:
                new = _argument_tags([lowers[i] for i in span])
            for i, tag in zip(span, new, strict=True):
                tags[i] = tag
    # Re-tokenise with the project's tokeniser, taking each token's tag from the HuRIC
    # token it starts in; refuse the command when the two tokenisations disagree.
    mine = tokenise(command.sentence)
    starts = {t.start: tag for t, tag in zip(command.tokens, tags, strict=True)}
    if len(mine) != len(command.tokens) or any(t.start not in starts for t in mine):
        return None
    return format_annotated(command.sentence, mine, [starts[t.start] for t in mine])


def agreement(
    commands: list[HuricCommand], parse: Callable[[str], Any]
) -> dict[str, dict[str, int]]:
    """Per mapped frame: how many frames, and how many whose verb and landmark agree.

    A frame agrees when the SDC whose verb covers the frame's lexical unit has the
    frame's modelled verb as its normalised verb, and the semantic head of the frame's
    landmark element lies inside a landmark (or, for a Direction, a relation) of that
    SDC or of the verb-less SDCs that follow it. ``parse`` maps text to a ParseResult;
    a LanguageError counts as disagreement.

    Examples
    --------
    >>> agreement([], print)
    {}
    """
    from factorgraph_nl.errors import LanguageError

    counts: dict[str, dict[str, int]] = {}
    for command in commands:
        try:
            sdcs = parse(command.sentence).sdcs
        except LanguageError:
            sdcs = ()
        for frame in command.frames:
            if frame.name not in MAPPED_FRAMES or not frame.lexical_unit:
                continue
            verb, wanted = MAPPED_FRAMES[frame.name]
            element = next((e for kind in wanted for e in frame.elements if e[0] == kind), None)
            if element is None:
                continue
            row = counts.setdefault(frame.name, {"frames": 0, "verb": 0, "landmark": 0, "both": 0})
            row["frames"] += 1
            lu_start = command.tokens[frame.lexical_unit[0]].start
            head = command.tokens[element[2]]
            group = _clause_of(sdcs, lu_start)
            verb_ok = bool(group) and group[0].verb_name == verb
            spans = [s.landmark for s in group] + (
                [s.relation for s in group] if element[0] == "Direction" else []
            )
            landmark_ok = any(
                p is not None and p.start <= head.start and head.end <= p.end for p in spans
            )
            row["verb"] += verb_ok
            row["landmark"] += landmark_ok
            row["both"] += verb_ok and landmark_ok
    return counts


def _clause_of(sdcs: tuple[Any, ...], char: int) -> list[Any]:
    for i, sdc in enumerate(sdcs):
        if sdc.verb is not None and sdc.verb.start <= char < sdc.verb.end:
            group = [sdc]
            for later in sdcs[i + 1 :]:
                if later.verb is not None:
                    break
                group.append(later)
            return group
    return []
