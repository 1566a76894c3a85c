"""What a pronoun or "here"/"there" stands for once the world is known.

The parser resolves what it can from the words alone (:mod:`.segment`): him, her, them and
they refer to the most recently mentioned person, "there" to the most recently mentioned
place, "me" to the speaker, and "here" to where the speaker is. What is left needs the
world, and this module decides it from plain data the grounding hands over (who is seen,
how far away, who speaks), so the rule is one function with one answer:

- a pronoun with no earlier person refers to the only person the robot can see, else to
  the nearest visible one; with nobody in view, to the only person there is; when the two
  nearest are about as near (within :data:`TIE_METRES`), or nobody is in view among
  several, it is ambiguous and the command is refused, naming the candidates;
- "here" is the speaker, or the robot itself when nobody speaks;
- "there" with no earlier place is refused.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from factorgraph_nl.errors import UnknownNameError
from factorgraph_nl.sdc import SDC

__all__ = ["PERSON_PRONOUNS", "TIE_METRES", "Sighting", "resolve_reference"]

PERSON_PRONOUNS = frozenset({"him", "her", "them", "they", "he", "she"})
#: Two visible people whose distances differ by less than this are equally "the nearest".
TIE_METRES = 0.5


@dataclass(frozen=True)
class Sighting:
    """A person as the robot sees them now: visible or not, how far, whether they speak.

    Examples
    --------
    >>> Sighting(visible=True, distance=3.0).speaker
    False
    """

    visible: bool
    distance: float
    speaker: bool = False


def resolve_reference(sdc: SDC, people: Mapping[str, Sighting]) -> str | None:
    """The phrase to ground in place of the clause's landmark, or ``None`` to keep it.

    Returns the earlier phrase a pronoun refers to, a person's name, ``"me"`` (the
    speaker) or ``"you"`` (the robot, for "here" with no speaker).

    Raises
    ------
    UnknownNameError
        When the reference is ambiguous or has nothing to refer to; the message lists the
        candidates and says how to name one.

    Examples
    --------
    >>> from factorgraph_nl.sdc import Phrase
    >>> follow_her = SDC(verb=Phrase("follow", 0, 6), landmark=Phrase("her", 7, 10),
    ...                  verb_lemma="follow", verb_name="follow")
    >>> resolve_reference(follow_her, {"ann": Sighting(True, 4.0), "bo": Sighting(False, 2.0)})
    'ann'
    >>> resolve_reference(follow_her, {"ann": Sighting(True, 4.0), "bo": Sighting(True, 4.2)})
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: ambiguous pronoun (two people in view ...) 'her'; ...
    """
    if sdc.landmark is None:
        return None
    word = sdc.landmark.lower.strip()
    referent = sdc.landmark_refers_to
    if word in PERSON_PRONOUNS:
        if referent:
            return referent
        return _nearest_visible(word, people)
    if word == "here":
        speakers = [name for name, seen in people.items() if seen.speaker]
        return "me" if speakers else "you"
    if word == "there":
        if referent:
            return referent
        raise UnknownNameError(
            "'there' refers to no place named before it",
            value=sdc.landmark.text,
            fix="name the place ('wait in the kitchen'), or name it earlier in the command",
        )
    return None


def _nearest_visible(word: str, people: Mapping[str, Sighting]) -> str:
    seen = sorted(
        ((s.distance, name) for name, s in people.items() if s.visible and not s.speaker),
    )
    others = sorted(name for name, s in people.items() if not s.speaker)
    if not seen and len(others) == 1:
        return others[0]  # nobody in view, but only one person there is to mean
    if not seen:
        raise UnknownNameError(
            "pronoun refers to nobody (no person is mentioned before it or in view)",
            value=word,
            choices=others or None,
            fix="name the person (e.g. 'follow the visitor') or start where they can be seen",
        )
    if len(seen) > 1 and seen[1][0] - seen[0][0] < TIE_METRES:
        tied = [name for distance, name in seen if distance - seen[0][0] < TIE_METRES]
        raise UnknownNameError(
            f"ambiguous pronoun ({_count(len(tied))} people in view are about as near)",
            value=word,
            choices=tied,
            fix="name the person you mean instead of the pronoun",
        )
    return seen[0][1]


def _count(n: int) -> str:
    return {2: "two", 3: "three", 4: "four"}.get(n, str(n))
