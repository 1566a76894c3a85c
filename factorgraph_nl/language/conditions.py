"""Conditions on clauses: "wait at the elevators | until Tom arrives", "when you see the nurse".

A condition is a subordinate clause that says when another clause starts or ends: a marker
(``until``/``till``, ``when``/``whenever``, ``once``, ``as soon as``, ``after``, ``before``)
followed by a small clause of its own, a subject and an event verb:

- a person arrives (``Tom arrives``, ``she gets here``, ``the visitor shows up``,
  ``he comes back``), optionally at a place (``arrives at the lobby``, ``is in the kitchen``);
- the robot reaches a place (``you reach the kitchen``, ``you get to the lobby``);
- the robot sees a person (``you see the nurse``) or a person comes into view
  (``the nurse appears``);
- a person stops or starts walking (``she stops``, ``he starts walking``), or leaves.

The conditions are cut out of the text before the tagger sees it (blanked to spaces, so
every span stays put) and parsed here by rule: the tagger was trained on commands without
them. Each is then attached to a clause: a condition before its clause ("When you see the
nurse, follow her") gates the first clause after it; one after its clause ("Follow Maria
until she stops") belongs to the nearest clause before it with a verb. A pronoun of the
gated clause that refers to nobody earlier refers to the condition's person ("follow
*her*": the nurse).

Plain sequencing is not a condition: "once you get there", "when you arrive", "when you
are done" mean "then".
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from factorgraph_nl.language.mentions import THIRD_PERSON
from factorgraph_nl.sdc import SDC, Condition, Phrase

__all__ = ["CONDITION_VERBS", "ConditionSpan", "attach_conditions", "cut_conditions"]

_MARKERS = {
    "until": "until",
    "till": "until",
    "til": "until",
    "when": "when",
    "whenever": "when",
    "once": "once",
    "as soon as": "as soon as",
    "after": "after",
    "before": "before",
}
_SUBJECT_PRONOUNS = ("he", "she", "they", "it", "you", "i", "we")
#: Pronouns a condition's subject may be, with the gated clause's pronouns they match.
_PRONOUN_OBJECTS = {"he": "him", "she": "her", "they": "them", "i": "me", "we": "us"}
# Event verbs as written -> (event lemma, the relation they imply, particles they take).
_VERB_FORMS: dict[str, str] = {}
for _lemma, _forms in {
    "arrive": "arrive arrives arrived arriving",
    "reach": "reach reaches reached",
    "get": "get gets got",
    "come": "come comes came",
    "enter": "enter enters entered",
    "see": "see sees saw spot spots spotted notice notices noticed",
    "appear": "appear appears appeared",
    "show": "show shows",
    "stop": "stop stops stopped",
    "start": "start starts started begin begins began",
    "leave": "leave leaves left",
    "be": "is are 's 're am",
}.items():
    for _form in _forms.split():
        _VERB_FORMS[_form] = _lemma

#: The event lemmas a parsed condition's verb may have.
CONDITION_VERBS: tuple[str, ...] = ("arrive", "reach", "see", "stop", "start", "leave")

_WORD = r"[A-Za-z][A-Za-z'-]*"
_NAME = r"(?-i:[A-Z][a-z]+)"
# A subject of one, two or three words: tried shortest first at each marker.
_SUBJECTS = (
    r"(?:" + r"|".join(_SUBJECT_PRONOUNS) + r"|" + _NAME + r")",
    r"(?:(?:the|a|an|your|my|our)\s+" + _WORD + r"|" + _NAME + r"\s+" + _NAME + r")",
    r"(?:(?:the|a|an|your|my|our)\s+" + _WORD + r"\s+" + _WORD + r")",
)
_MARKER_RE = re.compile(
    r"(?<![A-Za-z'])(?P<marker>as\s+soon\s+as|until|till|til|whenever|when|once|after|before)\s+",
    re.IGNORECASE,
)
_PATTERNS = tuple(
    re.compile(
        r"(?P<subject>" + subject + r")\s*(?P<verb>'s|'re|\s" + _WORD + r")(?P<rest>[^,;.!?]*)",
        re.IGNORECASE,
    )
    for subject in _SUBJECTS
)
_RELATIONS = ("at", "in", "into", "to", "inside")
_CUT_BEFORE = re.compile(r"\s+(?:and\s+)?then\b|\s+and\b", re.IGNORECASE)
_DONE_WORDS = frozenset({"there", "here", "done", "ready", "finished", "able", "can"})


@dataclass(frozen=True)
class ConditionSpan:
    """A condition found in the text: its kind, its words, and its parsed clause.

    Examples
    --------
    >>> text = "Wait here until Tom arrives."
    >>> blanked, spans = cut_conditions(text)
    >>> spans[0].kind, spans[0].phrase.text, spans[0].sdc.verb_lemma
    ('until', 'until Tom arrives', 'arrive')
    """

    kind: str
    phrase: Phrase
    sdc: SDC
    fronted: bool


def _phrase(text: str, start: int, end: int) -> Phrase:
    return Phrase(text[start:end], start, end)


def _parse_event(text: str, match: re.Match[str]) -> tuple[SDC, int] | None:
    """The condition's clause as an SDC, and where it ends; None when it is no condition."""
    subject = match.group("subject")
    s_start = match.start("subject")
    v_start = match.start("verb") + (1 if match.group("verb").startswith((" ", "\t")) else 0)
    verb_text = match.group("verb").strip()
    lemma = _VERB_FORMS.get(verb_text.lower())
    if lemma is None:
        return None
    rest = match.group("rest")
    r0 = match.start("rest")
    cut = _CUT_BEFORE.search(rest)
    if cut is not None:
        rest = rest[: cut.start()]
    words = [(m.group(0), r0 + m.start(), r0 + m.end()) for m in re.finditer(r"\S+", rest)]
    you = subject.lower() == "you"
    verb_end = v_start + len(verb_text)
    # Particles: "stops walking", "starts to walk", "shows up", "gets here", "comes into view".
    lower = [w.lower() for w, _, _ in words]
    relation = landmark = None
    if lemma in ("stop", "start"):
        if lower[:1] in (["walking"], ["moving"]):
            verb_end = words[0][2]
        elif lower[:2] in (["to", "walk"], ["to", "move"]):
            verb_end = words[1][2]
        elif lemma == "start":
            return None  # "once you start the machine": not a walking event
        words = []
    elif lemma in ("show", "appear") or (lemma == "come" and lower[:2] == ["into", "view"]):
        if lemma == "show" and lower[:1] != ["up"]:
            return None
        take = 1 if lemma == "show" else 2 if lemma == "come" else 0
        verb_end = words[take - 1][2] if take else verb_end
        words = words[take:]
        lemma = "arrive" if lemma == "show" else "see"
    elif lemma in ("get", "come") and lower[:1] in (["here"], ["back"], ["in"], ["over"]):
        if you and lower[:1] != ["back"]:
            return None  # "once you get here"
        verb_end = words[0][2]
        words = words[1:]
        lemma = "arrive"
    if lemma in ("get", "come", "be") and words and lower[0] in _RELATIONS:
        relation = _phrase(text, words[0][1], words[0][2])
        words = words[1:]
        lemma = "reach" if you else "arrive"
    elif lemma in ("get", "come", "be"):
        return None  # "when you are done", "once you get there"
    if lemma == "arrive" and words and words[0][0].lower() in _RELATIONS:
        relation = _phrase(text, words[0][1], words[0][2])
        words = words[1:]
    if lemma == "enter":
        lemma = "reach" if you else "arrive"
    if lemma == "arrive" and you:
        lemma = "reach"
    if lemma == "reach" and not you:
        lemma = "arrive"  # "when Sam reaches the copy room": Sam arrives there
    if words:
        if words[0][0].lower() in _DONE_WORDS:
            return None
        landmark = _phrase(text, words[0][1], words[-1][2])
    if lemma in ("reach", "see") and landmark is None:
        return None  # "when you arrive": plain sequencing
    figure = None if you else _phrase(text, s_start, s_start + len(subject))
    verb = _phrase(text, v_start, verb_end)
    sdc = SDC(
        figure=figure,
        verb=verb,
        relation=relation,
        landmark=landmark,
        verb_lemma=lemma,
        verb_name=lemma,
        relation_name=relation.lower if relation is not None else None,
    )
    return sdc, landmark.end if landmark is not None else verb.end


def cut_conditions(text: str) -> tuple[str, list[ConditionSpan]]:
    """The text with its conditions blanked (same length), and the conditions found.

    Examples
    --------
    >>> blanked, spans = cut_conditions("When you see the nurse, follow her.")
    >>> blanked.strip(" ,"), spans[0].kind, spans[0].sdc.to_json(), spans[0].fronted
    ('follow her.', 'when', {'figure': 'you', 'verb': 'see', 'relation': None, \
'landmark': 'the nurse'}, True)
    >>> cut_conditions("Once you get there, wait for Bob.")[1]
    []
    """
    spans: list[ConditionSpan] = []
    chars = list(text)
    for marker in _MARKER_RE.finditer(text):
        parsed = None
        for pattern in _PATTERNS:
            match = pattern.match(text, marker.end())
            parsed = _parse_event(text, match) if match is not None else None
            if parsed is not None:
                break
        if parsed is None:
            continue
        sdc, end = parsed
        kind = _MARKERS[" ".join(marker.group("marker").lower().split())]
        start = marker.start("marker")
        before = text[:start].rstrip()
        fronted = not before or before[-1] in ",.;:!?" or before.lower().endswith(("then", "and"))
        spans.append(ConditionSpan(kind, _phrase(text, start, end), sdc, fronted))
        cut_end = end
        if fronted and cut_end < len(text) and text[cut_end] == ",":
            cut_end += 1  # "When you see her, follow her": the comma goes with it
        for i in range(start, cut_end):
            chars[i] = " "
    return "".join(chars), spans


def _person_phrase(sdc: SDC) -> str | None:
    phrase = sdc.figure if sdc.figure is not None else sdc.landmark
    if phrase is None or sdc.verb_lemma == "reach":
        return None
    return phrase.lower


def attach_conditions(sdcs: Sequence[SDC], spans: Sequence[ConditionSpan]) -> tuple[SDC, ...]:
    """Attach each condition to its clause (see the module docstring).

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> sdcs = parse_command("Follow Maria until she stops, then come back.").sdcs
    >>> sdcs[0].condition.kind, sdcs[0].condition.refers_to, sdcs[1].condition is None
    ('until', 'maria', True)
    """
    out = list(sdcs)
    for span in spans:
        if span.fronted:
            target = next(
                (k for k, s in enumerate(out) if _start(s) >= span.phrase.end and s.verb), None
            )
        else:
            earlier = [k for k, s in enumerate(out) if _start(s) < span.phrase.start and s.verb]
            target = earlier[-1] if earlier else None
        if target is None:
            target = next((k for k, s in enumerate(out) if s.verb is not None), None)
        if target is None or out[target].condition is not None:
            continue
        condition_sdc = span.sdc
        refers_to = None
        who = condition_sdc.figure
        if who is not None and who.lower in _PRONOUN_OBJECTS:
            refers_to = _earlier_person(out, target, span)
        condition = Condition(span.kind, condition_sdc, span.phrase, refers_to)
        gated = out[target]
        person = refers_to or _person_phrase(condition_sdc)
        if (
            person is not None
            and gated.landmark is not None
            and gated.landmark.lower in THIRD_PERSON
            and (gated.landmark_refers_to is None or span.fronted)
        ):
            gated = replace(gated, landmark_refers_to=person)
        out[target] = replace(gated, condition=condition)
        if person is not None:  # "… until Tom arrives, then bring *him*": Tom
            for k in range(target + 1, len(out)):
                later = out[k]
                if (
                    later.landmark is not None
                    and later.landmark.start > span.phrase.end
                    and later.landmark.lower in THIRD_PERSON
                    and later.landmark_refers_to is None
                ):
                    out[k] = replace(later, landmark_refers_to=person)
    return tuple(out)


def _start(sdc: SDC) -> int:
    phrases = [p for p in (sdc.figure, sdc.verb, sdc.relation, sdc.landmark) if p is not None]
    return min(p.start for p in phrases) if phrases else 0


def _earlier_person(sdcs: Sequence[SDC], target: int, span: ConditionSpan) -> str | None:
    from factorgraph_nl.language.mentions import is_person

    for sdc in reversed(sdcs[: target + 1]):
        if sdc.landmark is not None and sdc.landmark.start < span.phrase.start:
            if sdc.landmark_refers_to and sdc.landmark_refers_to not in ("speaker", "here"):
                return sdc.landmark_refers_to
            if is_person(sdc.landmark) and sdc.landmark.lower not in THIRD_PERSON:
                return sdc.landmark.lower
    return None
