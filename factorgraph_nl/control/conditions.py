"""Conditions in the closed loop: the controller switches clauses on events it observes.

A clause may carry a condition (:class:`~factorgraph_nl.sdc.Condition`): "wait at the
elevators | *until Tom arrives*", "*when you see the nurse*, follow her". Its event is the
step at which the condition first holds (the event variable of the grounding graph,
:mod:`factorgraph_nl.graph.events`); the robot detects it from its own observations:

- **a person arrives**: seen within ``ARRIVE_RADIUS`` (2.5 m) of the robot, or inside the
  place the robot is in, or inside the place the condition names ("arrives at the lobby"),
  having been seen elsewhere first and walked ``START_DISTANCE`` since the clause began
  (someone already there, or whom the robot walked up to, has not arrived);
- **the robot reaches a place**: the robot is inside it;
- **a person comes into view** ("you see the nurse"): the sensor reports them, within
  ``SEE_RANGE`` (10 m) and with a clear line of sight on the map;
- **a person stops** walking: having walked ``STOP_WALKED`` (1.5 m) since the clause began,
  they moved less than ``still_distance`` over ``still_seconds`` (the controller's own
  stillness test); **starts** walking: ``START_DISTANCE`` (1.5 m) from where they stood;
- **a person leaves** a place: seen outside it, ``LEAVE_MARGIN`` (0.5 m) clear of it.

These numbers are the controller's own, stricter than what an observer would accept, so the
robot acts on an event only once it has surely happened.

How the controller uses the event:

- ``when``, ``once``, ``as soon as``, ``after``: when the gated clause's turn comes, the robot
  stands still until the event; the clause begins then (its history starts there);
- ``until``: the clause's own done-rules are off; it is done at the event, and the next
  clause starts;
- ``before``: the clause starts at once (doing it first is how it is done before the event).

Clauses the controller plans differently from their words:

- "go down the hall **until you reach the kitchen**": the clause is planned as going to the
  kitchen (the condition names where it ends);
- a bare "come back" / "return": back to the speaker when the scenario has one ("return to
  me"), else to where the robot started (a place ``where you started`` of radius
  ``START_RADIUS``, 1 m, added to the controller's world).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from factorgraph_nl.candidates.prediction import moved_within
from factorgraph_nl.control.controller_config import Switch
from factorgraph_nl.sdc import SDC, Phrase

__all__ = [
    "ARRIVE_RADIUS",
    "SEE_RANGE",
    "START_PLACE",
    "ConditionRules",
    "planned_clause",
]

ARRIVE_RADIUS = 2.5  # m
SEE_RANGE = 10.0  # m
STOP_WALKED = 1.5  # m
START_DISTANCE = 1.5  # m
LEAVE_MARGIN = 0.5  # m
START_RADIUS = 1.0  # m: the place "where you started"
#: The name of the place a bare "come back" returns to.
START_PLACE = "where you started"
_GATING = frozenset({"when", "once", "as soon as", "after"})
_PRONOUNS = frozenset({"he", "she", "they", "it", "him", "her", "them"})
_ARTICLES = ("the ", "a ", "an ", "your ", "my ", "our ")


def planned_clause(sdc: SDC) -> SDC:
    """The clause as the planner plans it: "go down the hall until you reach L" is "go to L".

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> clause = parse_command("Go down the hall until you reach the kitchen.").sdcs[0]
    >>> planned = planned_clause(clause)
    >>> planned.relation_name, planned.landmark_text, planned.condition.kind
    ('to', 'the kitchen', 'until')
    """
    condition = sdc.condition
    if condition is None or condition.kind != "until":
        return sdc
    event = condition.sdc
    if event.verb_lemma != "reach" or event.figure is not None or event.landmark is None:
        return sdc
    to = Phrase("to", event.landmark.start, event.landmark.start)
    return dataclasses.replace(
        sdc,
        verb_name="go" if sdc.verb_name in (None, "go") else sdc.verb_name,
        relation=to,
        relation_name="to",
        landmark=event.landmark,
        landmark_refers_to=None,
    )


def _bare_return(sdc: SDC) -> bool:
    return sdc.verb_name == "return" and sdc.landmark is None


class ConditionRules:
    """The controller's condition handling (a mixin: it uses the controller's state).

    Examples
    --------
    >>> from factorgraph_nl.control.controller import Controller
    >>> issubclass(Controller, ConditionRules)
    True
    """

    def _setup_conditions(self) -> None:
        planned = tuple(planned_clause(s) for s in self.sdcs)
        #: Clauses planned by other words than their own: their groundings are not reported.
        pairs = enumerate(zip(self.sdcs, planned, strict=True))
        self._rewritten = {k for k, (a, b) in pairs if a is not b}
        self.sdcs = planned
        self._events: dict[int, int] = {}  # clause -> observation step of its event
        self._away: set[int] = set()  # clauses whose arriving person has been seen elsewhere
        self._returns_grounded = False

    # ------------------------------------------------------------ bare "come back"
    def _ground_returns(self) -> None:
        """Give each bare "come back" a landmark: the speaker, else where the robot started."""
        if self._returns_grounded:
            return
        self._returns_grounded = True
        if not any(_bare_return(s) for s in self.sdcs):
            return
        out = []
        for sdc in self.sdcs:
            if _bare_return(sdc):
                self._rewritten.add(len(out))
            if _bare_return(sdc) and self.speaker is not None:
                sdc = dataclasses.replace(
                    sdc, landmark=Phrase("me", 0, 0), landmark_refers_to="speaker"
                )
            elif _bare_return(sdc):
                sdc = dataclasses.replace(
                    sdc,
                    relation=Phrase("to", 0, 0),
                    relation_name="to",
                    landmark=Phrase(START_PLACE, 0, 0),
                )
            out.append(sdc)
        self.sdcs = tuple(out)
        if self.speaker is None:
            from factorgraph_nl.world.places import Place, Places

            places = self.world.places
            start = Place.from_disc(START_PLACE, self.log.robot_xy, START_RADIUS, ("start",))
            self.world = dataclasses.replace(
                self.world,
                places=Places((*places.places, start), places.objects, places.source),
            )

    # ------------------------------------------------------------ events
    def _condition_person(self, k: int, text: str | None) -> str | None:
        condition = self.sdcs[k].condition
        if condition is not None and condition.refers_to:
            text = condition.refers_to
        if text is None:
            return None
        low = text.lower().strip()
        if low in _PRONOUNS:
            grounded = self.groundings.get(k)
            if grounded and grounded.get("kind") == "person":
                return grounded["name"]
            named = [p for p in self.log.people if p not in self.log.unnamed]
            return named[0] if len(named) == 1 else None
        for article in _ARTICLES:
            if low.startswith(article):
                low = low[len(article) :]
        for name in self.log.people:
            aliases = [a.lower() for a in self.aliases.get(name, ())]
            if low == name.lower() or low in aliases or low.split()[-1:] == [name.lower()]:
                return name
        return None

    def _place(self, text: str | None) -> Any:
        if not text:
            return None
        try:
            return self.world.places.place(text)
        except Exception:
            return None

    def _event_now(self, k: int) -> bool:
        """Whether clause ``k``'s condition holds at the latest observation."""
        event = self.sdcs[k].condition.sdc
        verb = event.verb_lemma
        robot = self.log.robot_xy
        if verb == "reach":
            place = self._place(event.landmark_text)
            return place is not None and bool(np.asarray(place.contains(robot[None]))[0])
        who = event.figure.text if event.figure is not None else event.landmark_text
        name = self._condition_person(k, who)
        if name is None or name not in self.log.people or not self.log.sees(name):
            return False
        xy = self.log.person_xy(name)
        track = self.log.person_history(name)[self._started[k] :]
        seen = track[~np.isnan(track).any(axis=1)]
        moved = float(np.linalg.norm(seen - seen[0], axis=1).max()) if len(seen) else 0.0
        if verb == "arrive":
            here = self._arrived_here(event, robot, xy)
            if not here:
                self._away.add(k)  # an arrival is coming from elsewhere
            return here and k in self._away and moved >= START_DISTANCE
        if verb == "see":
            if float(np.linalg.norm(xy - robot)) > SEE_RANGE:
                return False
            return bool(np.asarray(self.world.visibility.is_visible(robot[None], xy[None]))[0])
        if verb == "start":
            return moved >= START_DISTANCE
        if verb == "stop":
            steps = max(2, round(self.config.still_seconds / self.log.dt) + 1)
            still = moved_within(self.log.person_history(name), steps)
            return moved >= STOP_WALKED and still <= self.config.still_distance
        if verb == "leave":
            place = self._place(event.landmark_text)
            if place is None:
                return moved >= 2 * START_DISTANCE
            return float(np.asarray(place.distance(xy[None]))[0]) > LEAVE_MARGIN
        return False

    def _graph_sdcs(self, first: int, last: int) -> tuple[SDC, ...]:
        """The clauses ``first..last`` to plan; a condition that has held is no longer a
        variable (its event is in the past), so it is left out."""
        return tuple(
            dataclasses.replace(s, condition=None) if k in self._events else s
            for k, s in enumerate(self.sdcs[first : last + 1], start=first)
        )

    def _arrived_here(self, event: SDC, robot: np.ndarray, xy: np.ndarray) -> bool:
        place = self._place(event.landmark_text)
        if place is not None:
            return bool(np.asarray(place.contains(xy[None]))[0])
        if float(np.linalg.norm(xy - robot)) <= ARRIVE_RADIUS:
            return True
        rooms = self.world.places.containing(robot)  # "shows up": where the robot waits
        return any(bool(np.asarray(room.contains(xy[None]))[0]) for room in rooms)

    def _head(self) -> int:
        return self._group_start(self.active)

    def _waiting_for_condition(self) -> bool:
        """Whether the active clause waits for its condition (the robot stands still).

        Called once per observation. An ``until`` clause whose event has come is switched
        off here.
        """
        k = self._head()
        condition = self.sdcs[k].condition
        if condition is None or k in self._events:
            return False
        if condition.kind not in _GATING and condition.kind != "until":
            return False
        if not self._event_now(k):
            return condition.kind in _GATING
        self._events[k] = self.log.step_count
        if condition.kind == "until":
            self._switch_on_event(k)
            return False
        for j in range(k, self.active + 1):  # the gated clause begins now
            self._started[j] = self.log.step_count
        self._costs, self._pieces, self.route = [], None, None
        return False

    def _until_pending(self) -> bool:
        """Whether the active clause lasts until an event that has not come yet."""
        k = self._head()
        condition = self.sdcs[k].condition
        return condition is not None and condition.kind == "until" and k not in self._events

    def _switch_on_event(self, k: int) -> None:
        from factorgraph_nl.control.controller_config import Outcome

        xy = (float(self.log.robot_xy[0]), float(self.log.robot_xy[1]))
        self.switches.append(Switch(self.log.time, self.active, "until", xy))
        if self.active == len(self.sdcs) - 1:
            self.outcome = Outcome("completed", f"clause {self.active} until its condition held")
            return
        start = self.active + 1
        self.active = self._group_end(start)
        for j in range(start, self.active + 1):
            self._started[j] = self.log.step_count
        self._costs, self._pieces, self.route = [], None, None
