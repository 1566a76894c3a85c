"""People the robot was told about but has not seen yet: wait for them, don't give up.

A robot that sees only what is in line of sight may be told "meet me in the kitchen" or
"follow the doctor" before the speaker or the doctor is in view. The phrase then matches
nobody in the scene, and grounding it fails. :class:`UnseenPeople` turns that failure into
a wait while someone the robot knows of (``known``: the people its operator named, the
speaker included) has not been seen yet: the robot drives to the place the active clauses
name, when they name one ("meet me | in the kitchen"), and otherwise stands, re-planning as
usual, until they come into view (for a clause that brings them, the place is where they
are to go, not where they are: the robot stands). After :attr:`UnseenPeople.patience`
seconds without them the run fails, saying whom it never saw.

Examples
--------
>>> waiting = UnseenPeople(("maria", "tom"))
>>> waiting.missing(seen=("tom",))
('maria',)
>>> waiting.gives_up(time=10.0), waiting.gives_up(time=200.0)
(False, True)
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from factorgraph_nl.control.controller_config import Outcome
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.models.verb_roles import collects_landmark, evades_landmark, modelled_verb

__all__ = ["UnseenPeople", "UnseenWaiting"]


@dataclass
class UnseenPeople:
    """Who the robot knows of but has not seen, and how long it has waited for them.

    Examples
    --------
    >>> UnseenPeople(("me",)).missing(seen=())
    ('me',)
    """

    known: Sequence[str] = ()
    #: Seconds the robot waits for someone it was told about to come into view before the
    #: run fails: a walk across a floor of a large building at a person's pace.
    patience: float = 90.0
    since: float | None = field(default=None)

    def missing(self, seen: Iterable[str]) -> tuple[str, ...]:
        """The known people not seen yet (in the order they were named).

        Examples
        --------
        >>> UnseenPeople(("ann", "bob")).missing(seen=["bob"])
        ('ann',)
        """
        seen = set(seen)
        return tuple(name for name in self.known if name not in seen)

    def gives_up(self, time: float) -> bool:
        """Whether the wait that began at the first call has lasted longer than
        :attr:`patience` by ``time``.

        Examples
        --------
        >>> waiting = UnseenPeople(("ann",), patience=5.0)
        >>> waiting.gives_up(time=1.0), waiting.gives_up(time=7.0)
        (False, True)
        """
        if self.since is None:
            self.since = time
        return time - self.since > self.patience


class UnseenWaiting:
    """The controller's wait for someone not seen yet (a mixin: it uses its state).

    Examples
    --------
    >>> from factorgraph_nl.control.controller import Controller
    >>> issubclass(Controller, UnseenWaiting)
    True
    """

    def _wait_for_unseen(self, failure: str) -> bool:
        # A phrase that matches nobody while someone the robot was told of is still out of
        # view (control/unseen_people.py): drive to the place the clauses name, or stand,
        # and try again at the next re-plan. False: fail the run after all.
        log = self.log
        ever_seen = [n for n in log.people if not np.isnan(log.person_history(n)).all()]
        missing = self._unseen.missing(ever_seen)
        if not missing or "matches" not in failure:
            return False
        if self._unseen.gives_up(self.log.time):
            names = ", ".join(repr(name) for name in missing)
            self.outcome = Outcome(
                "failed", f"never saw {names} in {self._unseen.patience:.0f} s: {failure}"
            )
            return True
        here = self.log.robot_xy
        self.route = here.reshape(1, 2).copy()
        start = self._group_start(self.active)
        verb = modelled_verb(self.sdcs[start])
        if not collects_landmark(verb):
            # "meet me | in the kitchen": the kitchen is where they will be; wait there
            for k in range(self._first(), self._group_end(self.active) + 1):
                text = self.sdcs[k].landmark_text if self.sdcs[k].verb is None else None
                try:
                    place = self.world.places.place(text) if text else None
                    if place is not None:
                        goal = self.world.roadmap.free_point_in(place)
                        self.route = self.world.roadmap.route(here, goal)
                        return True
                except FgnlError:
                    continue
        # "Bring Tom | to the lounge" (the lounge is where he goes, not where he is), or a
        # clause that names no place: go and look for them, unless they are to be kept away
        # from. A building with everything looked at lately: stand, and look again later.
        if evades_landmark(verb):
            return True
        self._search.look(self.log.time, here)
        goal = self._search.next_goal(self.log.time, here)
        if goal is not None:
            with contextlib.suppress(FgnlError):  # unreachable from here: stand this once
                self.route = self.world.roadmap.route(here, goal)
        return True
