"""How the judge finds what a landmark phrase names: a place, an object's place, a person.

Groundings (from the trace) come first: a place by name; an object by name (or class) to the
place that contains it, else a disc around it; a person to their track. Without a grounding
the landmark text is looked up: "the kitchen" -> place ``kitchen``; "me" -> the speaker;
"the person", "him", "the nurse" -> the only person in the run, or the only one besides the
speaker; a person's own name -> that person.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from factorgraph_nl.sim.crowd import CROWD_PREFIX
from factorgraph_nl.sim.regions import Region
from factorgraph_nl.sim.rules import Thresholds
from factorgraph_nl.sim.trace import Grounding

__all__ = ["Landmarks"]

_PERSON_TEXT = frozenset(
    [
        "person",
        "people",
        "man",
        "woman",
        "guy",
        "lady",
        "someone",
        "visitor",
        "guest",
        "nurse",
        "doctor",
        "patient",
    ]
)
_SPEAKER_WORDS = frozenset({"me", "myself", "us"})
_PRONOUNS = frozenset({"him", "her", "them"})
_ARTICLE = re.compile(r"^(the|a|an|my|your|our|this|that)\s+")


@functools.cache
def _person_words() -> frozenset[str]:
    try:
        from factorgraph_nl.language.lexicon import PERSON_WORDS

        return _PERSON_TEXT | frozenset(PERSON_WORDS)
    except Exception:  # the language package is optional for judging
        return _PERSON_TEXT


class Landmarks:
    """Resolves landmark phrases to regions and people's tracks.

    Parameters
    ----------
    motion : Motion-like
        Anything with ``people``: name -> (T, 2) track.
    places : Places, World or mapping name -> Place, optional
    groundings : sequence of Grounding
    speaker : str, optional
        Who "me" is.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> motion = SimpleNamespace(people={"bob": np.zeros((2, 2))})
    >>> spot = Region.disc("spot", (1.0, 1.0), 1.0)
    >>> found = Landmarks(motion, {"spot": spot}, [])
    >>> found.person(0, "him"), found.region(1, "the spot", Thresholds()).name
    ('bob', 'spot')
    """

    def __init__(
        self,
        motion: Any,
        places: Any,
        groundings: Sequence[Grounding],
        speaker: str | None = None,
    ) -> None:
        self.motion = motion  # anything with .people
        self.speaker = speaker
        self.groundings = {g.sdc: g for g in reversed(list(groundings))}
        if hasattr(places, "places") and hasattr(places, "roadmap"):  # a World
            places = places.places
        self.places = places

    def _place(self, name: str) -> Any:
        if self.places is None:
            return None
        if isinstance(self.places, Mapping):
            return self.places.get(name)
        try:
            return self.places.place(name)
        except Exception:  # an unknown name is a failed clause, not a crash
            return None

    def _object_region(self, name: str, radius: float) -> Region | None:
        objects = getattr(self.places, "objects", ()) or ()
        found = [o for o in objects if o.name == name] or [
            o for o in objects if o.class_name == name
        ]
        if not found:
            return None
        xy = np.asarray(found[0].xy, dtype=float)
        for place in getattr(self.places, "places", ()) or ():
            if bool(np.asarray(place.contains(xy)).reshape(-1)[0]):
                return Region.of_place(place)
        return Region.disc(name, xy, radius)

    def sole_person(self) -> str | None:
        """The only person, or the only one besides the speaker. A crowd's bystanders
        (:data:`~factorgraph_nl.sim.crowd.CROWD_PREFIX`) do not count: no command can name
        or describe them.

        Examples
        --------
        >>> from types import SimpleNamespace
        >>> two = SimpleNamespace(people={"bob": np.zeros((1, 2)), "ann": np.ones((1, 2))})
        >>> found = Landmarks(two, None, [], speaker="ann")
        >>> found.sole_person()
        'bob'
        >>> crowd = SimpleNamespace(people={"bob": np.zeros((1, 2)), "bystander_1": np.ones(2)})
        >>> Landmarks(crowd, None, []).sole_person()
        'bob'
        """
        names = [name for name in self.motion.people if not name.startswith(CROWD_PREFIX)]
        if len(names) == 1:
            return names[0]
        others = [name for name in names if name != self.speaker]
        return others[0] if self.speaker in names and len(others) == 1 else None

    def person(self, index: int, text: str | None) -> str | None:
        """The person an SDC's landmark names, if it names one.

        Examples
        --------
        >>> from types import SimpleNamespace
        >>> two = SimpleNamespace(people={"bob": np.zeros((1, 2)), "ann": np.ones((1, 2))})
        >>> found = Landmarks(two, None, [], speaker="ann")
        >>> found.person(0, "me"), found.person(0, "the visitor"), found.person(0, "Bob")
        ('ann', 'bob', 'bob')
        """
        grounding = self.groundings.get(index)
        if grounding is not None:
            return grounding.name if grounding.kind == "person" else None
        if text is None:
            return None
        bare = _ARTICLE.sub("", text.strip().lower())
        if bare in self.motion.people:
            return bare
        words = bare.split()
        if bare in _SPEAKER_WORDS:
            return self.speaker if self.speaker in self.motion.people else self.sole_person()
        if bare in _PRONOUNS or (words and words[-1] in _person_words()):
            return self.sole_person()
        return None

    def region(self, index: int, text: str | None, th: Thresholds) -> Region | None:
        """The region an SDC's landmark names (a person becomes a moving disc).

        Examples
        --------
        >>> from types import SimpleNamespace
        >>> two = SimpleNamespace(people={"bob": np.zeros((1, 2)), "ann": np.ones((1, 2))})
        >>> found = Landmarks(two, None, [], speaker="ann")
        >>> found.region(0, "me", Thresholds()).is_person
        True
        """
        person = self.person(index, text)
        if person is not None:
            track = self.motion.people.get(person)
            return None if track is None else Region.moving(person, track, th.person_radius)
        grounding = self.groundings.get(index)
        names = [grounding.name] if grounding is not None else []
        if text is not None:
            names.append(_ARTICLE.sub("", text.strip().lower()))
        for name in names:
            if grounding is None or grounding.kind == "place":
                place = self._place(name)
                if place is not None:
                    return Region.of_place(place)
            found = self._object_region(name, th.object_radius)
            if found is not None:
                return found
        return None
