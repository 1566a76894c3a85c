"""The judge's reading of conditions: when a condition first holds, and the gate rule.

A clause may carry a condition (``fgnl parse --json``: ``"condition": {"kind", "sdc"}``).
The judge finds the *event*: the first step, from the clause's start, at which the
condition's clause holds on the run:

- ``P arrives [at|in L]``: P is inside L; without a place, P is within
  ``ARRIVE_DISTANCE`` (3 m) of the robot, or inside a place the robot is inside ("as soon as
  Bob shows up": in the lobby where the robot waits), having walked at least
  ``START_DISTANCE`` (1 m) since the clause began; someone already there when the clause
  begins has not arrived, nor has someone the robot walked up to;
- ``you reach L`` (also "get to", "enter"): the robot is inside L;
- ``you see P`` ("P comes into view"): P is within ``SEE_RANGE`` (12 m) of the robot with a
  clear line of sight on the map (distance only when the judge has no map);
- ``P stops [walking]``: as the follow rule reads it, at the step after P's last walking
  step (speed at least 0.1 m/s over a second), when P has walked at least ``STOP_WALKED``
  (1 m) since the clause began: a pause on the way is not the stop;
- ``P starts walking``: P is at least ``START_DISTANCE`` (1 m) from where they stood when
  the clause began (a step aside for the robot is not setting off);
- ``P leaves [L]``: P is outside L (without a place: ``LEAVE_DISTANCE``, 2 m, from where they
  stood).

Then, by kind:

- ``when``, ``once``, ``as soon as``, ``after``: the gated clause must not start before the
  event: until then the robot stays within ``GATE_DISTANCE`` (1 m) of where it was when the
  clause's turn came (the registered judge rule ``"condition gate"``). The clause is judged
  from the event on. A condition that never holds fails the clause.
- ``until``: the clause is judged on the steps from its start to the event, as if the run
  ended there, and the next clause starts at the event ("wait at the elevators until Tom
  arrives, then bring him": the robot waits in the elevator lobby until Tom comes).
- ``before``: the clause must be first satisfied before the event (any time, if the event
  never happens).

The pronoun of a condition ("until *she* stops") is the phrase the parser resolved it to,
else the person of the clause it gates, else the only person in the run.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.sim.judge_rules import ClauseContext, judge_rule
from factorgraph_nl.sim.rules import Check

__all__ = [
    "ARRIVE_DISTANCE",
    "GATE_DISTANCE",
    "SEE_RANGE",
    "Gate",
    "condition_gate",
    "event_holds",
    "gate_for",
]

ARRIVE_DISTANCE = 3.0  # m: a person this close to the robot has arrived
SEE_RANGE = 12.0  # m, with a clear line of sight
STOP_WALKED = 1.0  # m walked before a stop counts
START_DISTANCE = 1.0  # m
LEAVE_DISTANCE = 2.0  # m
GATE_DISTANCE = 1.0  # m: a gated clause has started once the robot is this far from its spot
_GATING = frozenset({"when", "once", "as soon as", "after"})
_PRONOUNS = frozenset({"he", "she", "they", "it", "him", "her", "them"})


@dataclass(frozen=True)
class Gate:
    """How a condition changes the judging of its clause.

    ``begin``: the step the clause is judged from; ``end``: one past its last step (None: the
    run's end); ``failure``: why the clause failed on its condition (None: it did not);
    ``event``: the step at which the condition first held (None: never); ``before``: the
    clause must be satisfied before ``event``.

    Examples
    --------
    >>> Gate(0, None, None, 12).end is None
    True
    """

    begin: int
    end: int | None
    failure: str | None
    event: int | None
    before: bool = False
    failed_step: int | None = None


def _words(condition: Mapping[str, Any]) -> str:
    sdc = condition.get("sdc") or {}
    who = sdc.get("figure") or "you"
    parts = [condition.get("kind"), who, sdc.get("verb"), sdc.get("relation"), sdc.get("landmark")]
    return " ".join(str(p) for p in parts if p)


def _person(condition: Mapping[str, Any], landmarks: Any, gated_person: str | None) -> str | None:
    sdc = condition.get("sdc") or {}
    figure = sdc.get("figure")
    text = condition.get("refers_to") or (
        figure if figure not in (None, "you") else sdc.get("landmark")
    )
    if text is None:
        return None
    if text in _PRONOUNS and gated_person is not None:
        return gated_person
    return landmarks.person(-1, text) or (gated_person if text in _PRONOUNS else None)


def _visible(places: Any, robot: np.ndarray, track: np.ndarray) -> np.ndarray:
    present = ~np.isnan(track).any(axis=1)
    near = np.zeros(len(track), dtype=bool)
    gap = np.linalg.norm(np.nan_to_num(track) - robot, axis=1)
    near[present] = gap[present] <= SEE_RANGE
    visibility = getattr(places, "visibility", None)
    if visibility is None or not near.any():
        return near
    index = np.flatnonzero(near)
    clear = np.asarray(visibility.is_visible(robot[index], track[index]), dtype=bool)
    near[index] = clear.reshape(-1)
    return near


def _arrivals(here: np.ndarray) -> np.ndarray:
    """``here`` without its leading run: someone already there when the clause began has
    not arrived (a robot that walks up to Tom has not waited for him to arrive)."""
    away = np.flatnonzero(~here)
    if away.size == 0:
        return np.zeros_like(here)
    out = here.copy()
    out[: away[0]] = False
    return out


def _same_room(landmarks: Any, robot: np.ndarray, track: np.ndarray) -> np.ndarray:
    """Per step, whether the person is inside a place the robot is inside."""
    places = getattr(landmarks.places, "places", None)
    if places is None and isinstance(landmarks.places, Mapping):
        places = list(landmarks.places.values())
    same = np.zeros(len(track), dtype=bool)
    for place in places or ():
        inside = getattr(place, "contains", None) or getattr(place, "inside", None)
        if inside is None:
            continue
        same |= np.asarray(inside(robot), dtype=bool) & np.asarray(
            inside(np.nan_to_num(track, nan=1e9)), dtype=bool
        )
    return same


def event_holds(
    condition: Mapping[str, Any],
    motion: Any,
    landmarks: Any,
    places: Any,
    start: int,
    thresholds: Any,
    gated_person: str | None = None,
) -> tuple[np.ndarray | None, str]:
    """Per step from ``start`` on, whether the condition holds; or None and why not.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> from factorgraph_nl.sim.landmarks import Landmarks
    >>> from factorgraph_nl.sim.rules import Thresholds
    >>> t = np.arange(6.0)
    >>> tom = np.stack([10 - 2 * t, 0 * t], axis=1)     # walks up to the robot at the origin
    >>> motion = SimpleNamespace(t=t, robot=np.zeros((6, 2)), people={"tom": tom})
    >>> found = Landmarks(motion, None, [])
    >>> arrives = {"kind": "until", "sdc": {"figure": "tom", "verb": "arrive"}}
    >>> event_holds(arrives, motion, found, None, 0, Thresholds())[0].tolist()
    [False, False, False, False, True, True]
    """
    sdc = condition.get("sdc") or {}
    verb = sdc.get("verb")
    robot = motion.robot[start:]
    region = None
    if sdc.get("landmark") and verb in ("arrive", "reach", "leave"):
        region = landmarks.region(-1, sdc["landmark"], thresholds)
        if region is None:
            return None, f"its condition's place {sdc['landmark']!r} names no place"
        region = region.from_step(start)
    if verb == "reach":
        if region is None:
            return None, "its condition names no place to reach"
        return np.asarray(region.inside(robot), dtype=bool), ""
    person = _person(condition, landmarks, gated_person)
    if person is None or person not in motion.people:
        return None, f"its condition names no person in the run ({sorted(motion.people)})"
    track = np.asarray(motion.people[person], dtype=float)[start:]
    present = ~np.isnan(track).any(axis=1)
    first = track[np.argmax(present)] if present.any() else np.zeros(2)
    moved = np.linalg.norm(np.nan_to_num(track, nan=0.0) - first, axis=1) * present
    if verb == "arrive":
        # P arrives: P came (walked at least START_DISTANCE), not the robot up to P.
        came = np.maximum.accumulate(moved) >= START_DISTANCE
        if region is not None:
            here = present & np.asarray(region.inside(np.nan_to_num(track)), dtype=bool)
        else:
            gap = np.linalg.norm(np.nan_to_num(track) - robot, axis=1)
            here = present & ((gap <= ARRIVE_DISTANCE) | _same_room(landmarks, robot, track))
        return _arrivals(here) & came, ""
    if verb == "see":
        return _visible(places, robot, track), ""
    if verb == "start":
        return moved >= START_DISTANCE, ""
    if verb == "leave":
        if region is not None:
            outside = ~np.asarray(region.inside(np.nan_to_num(track)), dtype=bool)
            return present & outside, ""
        return moved >= LEAVE_DISTANCE, ""
    if verb == "stop":
        # As the follow rule reads it: P stops at the step after their last walking step.
        from factorgraph_nl.sim.follow import walking
        from factorgraph_nl.sim.rules import Segment

        walks, _ = walking(Segment(start, motion.t[start:], robot, thresholds), track)
        holds = np.zeros(len(track), dtype=bool)
        if walks.any() and float(np.max(moved)) >= STOP_WALKED:
            holds[int(np.flatnonzero(walks)[-1]) + 1 :] = True
        return holds, ""
    return None, f"no event rule for the condition verb {verb!r}"


@judge_rule("condition gate")
def condition_gate(clause: ClauseContext) -> Check:
    """A gated clause must not start before its condition holds (see the module docstring).

    ``clause.extra["event"]`` is the local step at which the condition first held.
    ``holds[j]``: the robot stayed within ``GATE_DISTANCE`` of where it stood at the
    segment's start up to the event, and ``j`` is at or after the event.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> t = np.arange(4.0)
    >>> early = Segment(0, t, np.array([[0.0, 0], [2, 0], [4, 0], [6, 0]]), Thresholds())
    >>> check = condition_gate(ClauseContext("condition gate", None, None, None, early,
    ...                                      extra={"event": 2}))
    >>> check.holds.tolist(), check.explain(3)
    ([False, False, False, False], 'started before its condition held: 2.0 m away at t=1.0 s, \
the condition held at t=2.0 s')
    """
    seg = clause.segment
    event = int((clause.extra or {})["event"])
    moved = np.linalg.norm(seg.robot[: event + 1] - seg.robot[0], axis=1)
    left = np.flatnonzero(moved > GATE_DISTANCE)
    if left.size:
        step = int(left[0])
        why = (
            f"started before its condition held: {moved[step]:.1f} m away at "
            f"t={seg.t[step]:.1f} s, the condition held at t={seg.t[event]:.1f} s"
        )
        return Check(np.zeros(seg.size, dtype=bool), lambda j: why, lambda j: step)
    holds = np.arange(seg.size) >= event
    return Check(holds, lambda j: f"waited for its condition (held at t={seg.t[event]:.1f} s)")


def gate_for(
    condition: Mapping[str, Any] | None,
    start: int,
    motion: Any,
    landmarks: Any,
    places: Any,
    thresholds: Any,
    gated_person: str | None = None,
) -> Gate:
    """How clause judging starting at ``start`` is changed by its condition.

    Examples
    --------
    >>> gate_for(None, 3, None, None, None, None)
    Gate(begin=3, end=None, failure=None, event=None, before=False, failed_step=None)
    """
    if not condition:
        return Gate(start, None, None, None)
    from factorgraph_nl.sim.judge_rules import lookup_rule
    from factorgraph_nl.sim.rules import Segment

    kind = condition.get("kind")
    holds, why = event_holds(condition, motion, landmarks, places, start, thresholds, gated_person)
    words = _words(condition)
    if holds is None:
        return Gate(start, None, f"{why} ({words!r})", None, failed_step=start)
    hits = np.flatnonzero(holds)
    event = None if hits.size == 0 else start + int(hits[0])
    if kind == "before":
        return Gate(start, None, None, event, before=True)
    if event is None:
        return Gate(start, None, f"its condition never held ({words!r})", None)
    if kind == "until":
        return Gate(start, event + 1, None, event)
    if kind in _GATING:
        seg = Segment(start, motion.t[start:], motion.robot[start:], thresholds)
        rule = lookup_rule("condition gate")
        context = ClauseContext(
            "condition gate", None, None, None, seg, extra={"event": event - start}
        )
        check = rule.function(context) if rule is not None else condition_gate(context)
        if not bool(check.holds[-1]):
            broke = check.broken_at(seg.size - 1)
            return Gate(
                start,
                None,
                f"{check.explain(seg.size - 1)} ({words!r})",
                event,
                failed_step=None if broke is None else start + broke,
            )
        return Gate(event, None, None, event)
    return Gate(start, None, None, None)
