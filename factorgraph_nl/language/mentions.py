"""Mentions of people: which landmark phrases name a person, and the pronouns for them."""

from __future__ import annotations

from factorgraph_nl.language.lexicon import PERSON_WORDS, PLACE_WORDS
from factorgraph_nl.sdc import Phrase

__all__ = ["SPEAKER_WORDS", "THIRD_PERSON", "is_person"]

#: Pronouns that refer to the last person mentioned.
THIRD_PERSON = frozenset({"him", "her", "them"})
#: Pronouns that refer to the speaker.
SPEAKER_WORDS = frozenset({"me", "us", "myself"})


def is_person(phrase: Phrase | None) -> bool:
    """Whether a landmark phrase names a person: a role noun, a pronoun, or a proper name.

    Examples
    --------
    >>> is_person(Phrase("the nurse", 0, 9)), is_person(Phrase("Tom", 0, 3))
    (True, True)
    >>> is_person(Phrase("the Kitchen", 0, 11)), is_person(Phrase("room 214", 0, 8))
    (False, False)
    """
    if phrase is None:
        return False
    words = phrase.text.replace("'s", "").split()
    lowers = [w.lower().strip(".,") for w in words]
    if any(w in PLACE_WORDS or w.rstrip("s") in PLACE_WORDS for w in lowers):
        return False
    if any(w in PERSON_WORDS or w.rstrip("s") in PERSON_WORDS for w in lowers):
        return True
    if lowers and lowers[-1] in THIRD_PERSON | SPEAKER_WORDS:
        return True
    # A capitalised word that is not a number reads as a name ("Tom", "Dr. Lee").
    return any(w[:1].isupper() and w.isalpha() for w in words)
