"""Clause-level rules after segmentation: what everyday speech leaves out or runs together.

Each rule reads only the SDCs and the text between them (no world):

- **ellipsis**: a clause with no verb after a joiner ("…, then the study") takes the motion
  verb before it, and "to" when it has no relation ("… and then to the lab" keeps "into");
- **return**: "come back", "go back" and "return" with no destination are the verb
  ``return``; "return to the dock" is going there;
- **serial verbs**: "go meet", "go get", "come find" have the second verb as lemma (the
  normalised verb is the phrase's: "go get" is bring, "come find" is meet); "go and meet
  Rosa" drops the bare "go";
- **particle verbs**: "get / keep / stay away from" a person is avoid; from a place it is
  going away from that place;
- **people described**: "the woman | in the red shirt" is one landmark when what follows
  "in"/"with" is something worn or carried;
- **fronted place phrases**: "At the elevators, turn left" puts the place after the turn.
"""

from __future__ import annotations

from dataclasses import replace

from factorgraph_nl.language.lexicon import KNOWN_VERBS, VERB_NAMES
from factorgraph_nl.language.mentions import is_person
from factorgraph_nl.sdc import SDC, Phrase

__all__ = ["everyday_rules"]


def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


_JOINERS = _words("and then next finally after afterwards also , ;")
_GO_LEMMAS = frozenset(k for k, v in VERB_NAMES.items() if v == "go") - {"return", "leave"}
_BACK_VERBS = _words("come go get head walk move drive run hurry")
_SERIAL_FIRST = _words("go come")
_VERBS = frozenset(VERB_NAMES) | KNOWN_VERBS
_AWAY = ("away from", "clear of")
# Things worn or carried: "the woman in the red shirt", "the man with the cart".
_APPEARANCE = _words(
    "shirt t-shirt tshirt hoodie sweater jumper jacket coat suit dress skirt uniform vest "
    "cap hat helmet scarf tie glasses sunglasses boots shoes jeans trousers pants shorts "
    "cardigan blazer gown apron mask badge cart trolley stroller pram wheelchair crutches "
    "cane walker backpack bag briefcase suitcase box umbrella dog clipboard ladder laptop "
    "phone tray flowers beard hair headphones lanyard"
)
# Words for groups of people that no lexicon marks as a person.
_GROUPS = _words("crowd crowds group groups audience reporters visitors staff team")


def _gap(text: str, before: SDC, after: SDC) -> list[str]:
    last = max(p.end for p in (before.figure, before.verb, before.relation, before.landmark) if p)
    first = min(p.start for p in (after.figure, after.verb, after.relation, after.landmark) if p)
    return text[last:first].lower().replace(",", " , ").replace(";", " ; ").split()


def _after_joiner(text: str, before: SDC, after: SDC) -> bool:
    return any(w in _JOINERS for w in _gap(text, before, after))


def _a_person(sdc: SDC) -> bool:
    if sdc.landmark_refers_to is not None:
        return True
    words = (sdc.landmark_text or "").split()
    return is_person(sdc.landmark) or any(w in _GROUPS for w in words)


def _ellipsis(text: str, sdcs: list[SDC]) -> list[SDC]:
    out: list[SDC] = []
    for sdc in sdcs:
        owner = next((s for s in reversed(out) if s.verb is not None), None)
        if (
            sdc.verb is None
            and out
            and owner is not None
            and owner.verb_name == "go"
            and owner.verb_lemma in _GO_LEMMAS
            and sdc.landmark is not None
            and _after_joiner(text, out[-1], sdc)
        ):
            # The clause is a task of its own, as if the verb were written again ("and then
            # (go) to the study"); its verb phrase is the one it inherits, where it was written.
            sdc = replace(
                sdc,
                verb=owner.verb,
                verb_lemma=owner.verb_lemma,
                verb_name="go",
                relation_name=sdc.relation_name or "to",
                notes=(*sdc.notes, f"no verb: {owner.verb_lemma!r} carried over"),
            )
        out.append(sdc)
    return out


def _return(text: str, sdcs: list[SDC]) -> list[SDC]:
    out: list[SDC] = []
    for sdc in sdcs:
        bare_back = (
            sdc.verb_lemma in _BACK_VERBS
            and sdc.relation is not None
            and sdc.relation.lower == "back"
            and sdc.landmark is None
        )
        if bare_back and sdc.verb is not None and sdc.relation is not None:
            # the verb phrase is "come back" as written
            start, end = sdc.verb.start, sdc.relation.end
            sdc = replace(sdc, verb=Phrase(" ".join(text[start:end].split()), start, end))
        if bare_back or (sdc.verb_lemma == "return" and sdc.relation is None and not sdc.landmark):
            sdc = replace(sdc, relation=None, relation_name=None, verb_lemma="return")
            sdc = replace(sdc, verb_name="return")
        out.append(sdc)
    return out


def _serial(text: str, sdcs: list[SDC]) -> list[SDC]:
    out: list[SDC] = []
    for sdc in sdcs:
        words = (sdc.verb_lemma or "").split()
        if len(words) == 2 and words[0] in _SERIAL_FIRST and words[1] in _VERBS:
            sdc = replace(sdc, verb_lemma=words[1])
        previous = out[-1] if out else None
        if (
            previous is not None
            and previous.verb_lemma in _SERIAL_FIRST
            and previous.relation is None
            and previous.landmark is None
            and sdc.verb is not None
            and _gap(text, previous, sdc) == ["and"]
        ):
            out[-1] = sdc  # "go and meet Rosa": the meeting is the task
            continue
        out.append(sdc)
    return out


def _particle(sdcs: list[SDC]) -> list[SDC]:
    out: list[SDC] = []
    for sdc in sdcs:
        lemma = sdc.verb_lemma or ""
        away = next((a for a in _AWAY if lemma.endswith(" " + a)), None)
        if (
            away is not None
            and sdc.verb is not None
            and sdc.relation is None
            and sdc.landmark is not None
            and not _a_person(sdc)
        ):
            first = lemma.split()[0]
            verb = Phrase(sdc.verb.text.split()[0], sdc.verb.start, sdc.verb.start + len(first))
            sdc = replace(
                sdc,
                verb=verb,
                verb_lemma=first,
                verb_name="go",
                relation_name="away from",
                notes=(*sdc.notes, f"{lemma!r} a place: read as 'go away from'"),
            )
        out.append(sdc)
    return out


def _described(text: str, sdcs: list[SDC]) -> list[SDC]:
    out: list[SDC] = []
    for sdc in sdcs:
        previous = out[-1] if out else None
        words = (sdc.landmark_text or "").split()
        if (
            previous is not None
            and sdc.verb is None
            and sdc.relation is not None
            and sdc.relation.lower in ("in", "with", "wearing", "carrying")
            and words
            and words[-1] in _APPEARANCE
            and previous.landmark is not None
            and previous.relation is None
            and _a_person(previous)
            and previous.landmark.end <= sdc.relation.start
        ):
            start, end = previous.landmark.start, sdc.landmark.end
            merged = Phrase(" ".join(text[start:end].split()), start, end)
            out[-1] = replace(previous, landmark=merged)
            continue
        out.append(sdc)
    return out


def _fronted(sdcs: list[SDC]) -> list[SDC]:
    lead = 0
    while lead < len(sdcs) and sdcs[lead].verb_lemma is None:
        lead += 1
    if lead == 0 or lead == len(sdcs):
        return sdcs
    return [sdcs[lead], *sdcs[:lead], *sdcs[lead + 1 :]]


def everyday_rules(text: str, sdcs: list[SDC]) -> list[SDC]:
    """Apply the rules of this module, in order, to segmented SDCs.

    Examples
    --------
    >>> from factorgraph_nl.language.segment import build_sdcs
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> text = "Go to the bathroom and then the study"
    >>> tags = ["B-V", "B-R", "B-L", "I-L", "O", "O", "B-L", "I-L"]
    >>> [c.to_json() for c in build_sdcs(text, tokenise(text), tags)]  # calls everyday_rules
    [{'figure': 'you', 'verb': 'go', 'relation': 'to', 'landmark': 'the bathroom'},
     {'figure': 'you', 'verb': 'go', 'relation': 'to', 'landmark': 'the study'}]
    """
    sdcs = _serial(text, sdcs)
    sdcs = _return(text, sdcs)
    sdcs = _particle(sdcs)
    sdcs = _described(text, sdcs)
    sdcs = _ellipsis(text, sdcs)
    return _fronted(sdcs)
