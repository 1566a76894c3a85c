"""Route directions in the SDC sequence: turns, ordinal doors, the hall.

People describe routes: "turn left at the kitchen", "take a right", "take the second door
on your right", "go down the hall", "go to the end of the hall". The tagger reads their
words, but not as routes (it drops "on your right", and reads "a left" as a landmark), so
:func:`route_sdcs` rewrites its SDCs into a fixed shape, kept inside the four fields of
``fgnl parse --json``:

=========================================  =================================================
command                                    SDC (verb, relation, landmark)
=========================================  =================================================
Turn left.                                 ``turn``, ``left``, none
Take a left. / Make a right.               ``take``, none, ``a left`` (the verb is ``turn``)
Turn right at the kitchen.                 ``turn``, ``right``, none; then none, ``at``,
                                           ``the kitchen`` (the place of the turn)
Turn left at the second junction.          ``turn``, ``left``, none; none, ``at``,
                                           ``the second junction``
Take the second door on your right.        ``take``, ``on your right``, ``the second door``
Enter the first room on the left.          ``enter``, ``on your left``, ``the first room``
Go down the hall. / Go straight.           ``go``, ``down``, ``the hall`` / ``go``, ``forward``
Go to the end of the hall.                 ``go``, ``to``, ``the end of the hall``
=========================================  =================================================

:func:`route_steps` reads a command's SDCs back as :class:`RouteStep` records (what kind of
route direction, which side, which ordinal), ``None`` for an SDC that is not one; the place
clause after a turn ("| at the kitchen") is read as the place of that turn (kind
``turn place``). The planner and the judge both read route clauses through it.

Examples
--------
>>> from factorgraph_nl.language.parser import parse_command
>>> [s.to_json() for s in parse_command("Take the second door on your right.").sdcs]
... # doctest: +NORMALIZE_WHITESPACE
[{'figure': 'you', 'verb': 'take', 'relation': 'on your right', 'landmark': 'the second door'}]
>>> route_steps(parse_command("Take a left at the lounge.").sdcs)
... # doctest: +NORMALIZE_WHITESPACE
(RouteStep(kind='turn', side='left', ordinal=None, thing=None, at='the lounge'),
 RouteStep(kind='turn place', side='left', ordinal=None, thing=None, at='the lounge'))
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from factorgraph_nl.sdc import SDC, Phrase

__all__ = [
    "ORDINALS",
    "SIDE_RELATIONS",
    "RouteStep",
    "names_a_junction",
    "route_of",
    "route_sdcs",
    "route_steps",
]

#: Ordinal words and the count they give (-1: the last one).
ORDINALS: dict[str, int] = {
    "first": 1,
    "next": 1,
    "1st": 1,
    "second": 2,
    "2nd": 2,
    "third": 3,
    "3rd": 3,
    "fourth": 4,
    "4th": 4,
    "fifth": 5,
    "5th": 5,
    "last": -1,
}
#: The relations that put a landmark on one side of the robot.
SIDE_RELATIONS: dict[str, str] = {"on your left": "left", "on your right": "right"}
_DOORS = {"door": "door", "doorway": "door", "opening": "door", "room": "room", "office": "room"}
_JUNCTIONS = ("junction", "intersection", "corner", "crossing", "turn", "turning", "corridor")
_HALLS = ("hall", "hallway", "corridor")
_TAKE_A_TURN = frozenset({"take", "make", "hang", "bear", "veer", "go"})
_DESTINATIONS = frozenset({"to", "into", "towards", "toward", "until", "up to"})
_TURN_PLACE_RELATIONS = frozenset({"at", "by", "past", "after", "near"})
_ORDINAL = r"(?P<ord>" + "|".join(ORDINALS) + r")"
_NOUN = r"(?P<noun>" + "|".join(sorted({*_DOORS, *_JUNCTIONS}, key=len, reverse=True)) + r")s?"
_ORDINAL_PHRASE = re.compile(rf"^(?:the\s+)?{_ORDINAL}\s+(?:\w+\s+)?{_NOUN}$")
_SIDE_AFTER = re.compile(r"^[\s,]*(?:on|to)\s+(?:your|the)\s+(?P<side>left|right)\b", re.I)
_SIDE_WORD = re.compile(r"^(?:a\s+|the\s+|your\s+)?(?P<side>left|right)$")
_TAKE_A_SIDE = re.compile(
    r"\b(?P<verb>make|take|hang)\s+(?P<side>(?:a|the)\s+(?:left|right))\b", re.I
)
_HALL = re.compile(r"^(?:the|this|that)\s+(?:" + "|".join(_HALLS) + r")$")
_HALL_END = re.compile(r"^the\s+end\s+of\s+(?:the|this|that)\s+(?:" + "|".join(_HALLS) + r")$")


@dataclass(frozen=True)
class RouteStep:
    """What a route clause asks for.

    Attributes
    ----------
    kind : {"turn", "turn place", "door", "hall", "hall end", "straight"}
        ``turn``: change heading at a junction; ``turn place``: the place clause of a turn
        ("turn left | at the kitchen"); ``door``: go through an opening; ``hall``: go on
        along the corridor; ``hall end``: to its far end; ``straight``: ahead without
        turning.
    side : {"left", "right"} or None
    ordinal : int or None
        Which one, counted along the robot's heading (1 first, -1 last); None: any.
    thing : {"door", "room", "junction"} or None
        What the ordinal counts.
    at : str or None
        For a turn at a named landmark ("at the kitchen"), its phrase.

    Examples
    --------
    >>> RouteStep("door", "right", 2, "door").ordinal
    2
    """

    kind: str
    side: str | None = None
    ordinal: int | None = None
    thing: str | None = None
    at: str | None = None


def names_a_junction(text: str | None) -> bool:
    """Whether a turn's place is a part of the corridors ("the corridor", "the next
    junction", "the end of the hall"), found on the roadmap, rather than a named place.

    Examples
    --------
    >>> names_a_junction("corridor"), names_a_junction("the end of the hall")
    (True, True)
    >>> names_a_junction("the dry erase board")
    False
    """
    words = {w.rstrip("s") for w in " ".join((text or "").lower().split()).split()}
    return bool(words & {*_JUNCTIONS, *_HALLS, "end"})


def _ordinal(text: str | None) -> tuple[int, str] | None:
    """``(count, noun)`` of an ordinal phrase ("the second door" -> (2, "door")), or None."""
    if not text:
        return None
    found = _ORDINAL_PHRASE.match(" ".join(text.lower().split()))
    if found is None:
        return None
    noun = found["noun"]
    return ORDINALS[found["ord"]], _DOORS.get(noun, "junction")


def route_of(sdc: SDC) -> RouteStep | None:
    """The route direction an SDC gives, or None (see the module docstring for the shapes).

    Examples
    --------
    >>> from factorgraph_nl.testing import sdc
    >>> route_of(sdc("turn", "left", None))
    RouteStep(kind='turn', side='left', ordinal=None, thing=None, at=None)
    >>> route_of(sdc("take", None, "a right")).side
    'right'
    >>> route_of(sdc("take", "on your right", "the second door"))
    RouteStep(kind='door', side='right', ordinal=2, thing='door', at=None)
    >>> route_of(sdc("go", "down", "the hall")).kind, route_of(sdc("go", "to", "the kitchen"))
    ('hall', None)
    """
    relation = (sdc.relation_name or "").lower()
    landmark = sdc.landmark_text
    lemma = (sdc.verb_lemma or "").lower()
    ordinal = _ordinal(landmark)
    side = relation if relation in ("left", "right") else _side_phrase(sdc)
    turning = "turn" in ((sdc.verb_name or "").lower(), lemma) or (
        lemma in _TAKE_A_TURN and _side_phrase(sdc) is not None
    )
    if turning and side is not None:
        return RouteStep("turn", side)
    if relation in SIDE_RELATIONS and ordinal is not None:
        side = SIDE_RELATIONS[relation]
        if ordinal[1] == "junction":
            return RouteStep("turn", side, ordinal[0], "junction")
        return RouteStep("door", side, ordinal[0], ordinal[1])
    if landmark is not None and relation in ("down", "along", "up") and _HALL.match(landmark):
        return RouteStep("hall")
    if landmark is not None and relation in ("to", "until") and _HALL_END.match(landmark):
        return RouteStep("hall end")
    if landmark is None and relation == "forward" and (sdc.verb_name in (None, "go")):
        return RouteStep("straight")
    return None


def _side_after(text: str, end: int) -> Phrase | None:
    """ "on your right" (or "to the left") right after ``end`` in ``text``, as a Phrase."""
    found = _SIDE_AFTER.match(text[end:])
    if found is None:
        return None
    start = end + len(text[end:]) - len(text[end:].lstrip(" ,"))
    return Phrase(text[start : end + found.end()], start, end + found.end())


def _side_phrase(sdc: SDC) -> str | None:
    """ "left"/"right" when the SDC's landmark is only a side ("a left", "the right")."""
    if sdc.landmark is None:
        return None
    found = _SIDE_WORD.match(" ".join(sdc.landmark.lower.split()))
    return None if found is None else found["side"]


def _rewrite(text: str, sdc: SDC) -> SDC:
    if sdc.landmark is not None and _ordinal(sdc.landmark_text) is not None:
        if (sdc.relation_name or "") in SIDE_RELATIONS:
            return sdc
        phrase = _side_after(text, sdc.landmark.end)
        if phrase is not None:
            name = "on your " + phrase.text.split()[-1].lower()
            verb = sdc.verb_name if sdc.verb_name not in (None, "bring") else "go"
            return replace(sdc, relation=phrase, relation_name=name, verb_name=verb)
    return sdc


def _missed_turns(text: str, sdcs: tuple[SDC, ...]) -> tuple[SDC, ...]:
    """Turns the tagger read no clause in at all ("Make a right.", "Hang a left"): added,
    as it reads "make a left at the lounge" when it does (verb ``take``, read as a turn)."""
    added = []
    for found in _TAKE_A_SIDE.finditer(text):
        start, end = found.span()
        covered = any(
            p is not None and p.start < end and start < p.end
            for s in sdcs
            for p in (s.verb, s.relation, s.landmark)
        )
        if not covered:
            verb = Phrase(found["verb"], found.start("verb"), found.end("verb"))
            side = Phrase(found["side"], found.start("side"), found.end("side"))
            added.append(SDC(verb=verb, landmark=side, verb_lemma="take", verb_name="turn"))
    if not added:
        return sdcs
    return tuple(sorted((*sdcs, *added), key=_start))


def _start(sdc: SDC) -> int:
    return min(p.start for p in (sdc.figure, sdc.verb, sdc.relation, sdc.landmark) if p)


def _within(sdc: SDC, span: tuple[int, int]) -> bool:
    phrases = [p for p in (sdc.relation, sdc.landmark) if p is not None]
    return bool(phrases) and all(span[0] <= p.start and p.end <= span[1] for p in phrases)


def route_sdcs(text: str, sdcs: tuple[SDC, ...]) -> tuple[SDC, ...]:
    """The parser's SDCs with route directions in the shapes :func:`route_of` reads.

    ``text`` is the command the SDCs' spans point into. An ordinal landmark followed by
    "on your right" (or "on the left") takes it as its relation.

    Examples
    --------
    >>> from factorgraph_nl.sdc import Phrase
    >>> text = "Take the first door on the left."
    >>> door = SDC(verb=Phrase("Take", 0, 4), landmark=Phrase("the first door", 5, 19),
    ...            verb_lemma="take", verb_name="bring")
    >>> [s.to_json() for s in route_sdcs(text, (door,))]
    ... # doctest: +NORMALIZE_WHITESPACE
    [{'figure': 'you', 'verb': 'take', 'relation': 'on your left', 'landmark': 'the first door'}]

    A turn the tagger read nothing in is added:

    >>> [s.to_json() for s in route_sdcs("Make a right.", ())]
    [{'figure': 'you', 'verb': 'take', 'relation': None, 'landmark': 'a right'}]
    """
    sdcs = _missed_turns(text, tuple(sdcs))
    out: list[SDC] = []
    taken: tuple[int, int] | None = None  # the span of a side phrase read into a clause
    for sdc in sdcs:
        if taken is not None and sdc.verb is None and _within(sdc, taken):
            continue  # "... the third door | on the left": already the door's side
        sdc = _rewrite(text, sdc)
        if (sdc.relation_name or "") in SIDE_RELATIONS and sdc.relation is not None:
            taken = (sdc.relation.start, sdc.relation.end)
        out.append(sdc)
    return tuple(out)


def route_steps(sdcs) -> tuple[RouteStep | None, ...]:
    """The route direction of every SDC of a command (``None`` where it gives none).

    A verbless place clause right after a turn ("turn left | at the kitchen", "at the
    stairs, turn left") is the place of that turn: both read as the turn with ``at`` set.

    Examples
    --------
    >>> from factorgraph_nl.testing import sdc
    >>> steps = route_steps([sdc("turn", "right", None), sdc(None, "at", "the second junction"),
    ...                      sdc("go", "to", "the kitchen")])
    >>> steps[0]
    RouteStep(kind='turn', side='right', ordinal=2, thing='junction', at=None)
    >>> steps[1].kind, steps[2]
    ('turn place', None)
    >>> route_steps([sdc("go", "down", "the hall"), sdc(None, "to", "the elevators")])
    (None, None)
    """
    sdcs = list(sdcs)
    steps: list[RouteStep | None] = [route_of(s) for s in sdcs]
    for k in range(len(sdcs) - 1):
        after = sdcs[k + 1]
        if (
            steps[k] is not None
            and steps[k].kind == "hall"
            and after.verb is None
            and (after.relation_name or "") in _DESTINATIONS
        ):
            steps[k] = None  # "down the hall | to the elevators": the hall leads to a place
    for k in range(len(sdcs) - 1):
        turn, place = steps[k], sdcs[k + 1]
        if (
            turn is None
            or turn.kind != "turn"
            or place.verb is not None
            or (place.relation_name or "") not in _TURN_PLACE_RELATIONS
            or place.landmark is None
        ):
            continue
        ordinal = _ordinal(place.landmark_text)
        if ordinal is not None and ordinal[1] == "junction":
            turn = replace(turn, ordinal=ordinal[0], thing="junction")
        else:
            turn = replace(turn, at=place.landmark_text)
        steps[k] = turn
        steps[k + 1] = replace(turn, kind="turn place")
    return tuple(steps)
