"""The judge's rules for wait, stop and come back (return), and come.

- ``wait for P [at L]``: when P first comes within ``wait_arrive_distance`` (2 m) of the
  robot, the robot is inside L (when given) and has not left L since it first entered it;
  with no L, the robot has stayed within ``wait_stay_distance`` (1 m) of where the clause
  began until then.
- ``wait at L``: the robot is inside L and has stayed inside since it first entered.
  A bare ``wait`` is ``stop``.
- ``stop``: within ``stop_grace`` (2 s) of the clause's start the robot halts, and then
  stays within ``stop_distance`` (0.5 m) of where it halted ("go to the kitchen and stop":
  a robot that rolls a metre further in after entering has stopped).
- ``come back`` / ``return``: the robot ends within ``return_distance`` (1.5 m) of the
  speaker when the run has one, else of where it started the run. With a place ("return
  to the kitchen") it is ``go to`` that place; with a person ("come back to me") it ends
  within ``return_distance`` of them.
- ``come``: ``come back`` is return, ``come with P`` is follow, anything else is go.
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.sim.follow import follow_rule
from factorgraph_nl.sim.judge_rules import ClauseContext, judge_rule
from factorgraph_nl.sim.rules import Check, relation_check
from factorgraph_nl.sim.verbs import go_rule

__all__ = ["come_rule", "return_rule", "stop_rule", "wait_rule"]


def _stays_near(clause: ClauseContext, limit: float, what: str, grace: float = 0.0) -> Check:
    """Holds at j when the robot, from ``grace`` seconds into the clause (or j, if sooner)
    to j, stays within ``limit`` of where it was then."""
    seg = clause.segment
    anchor_step = int(np.searchsorted(seg.t - seg.t[0], grace - 1e-9))
    n = seg.size
    holds = np.zeros(n, dtype=bool)
    farthest = np.zeros(n)
    for j in range(n):
        a = min(anchor_step, j)
        moved = np.linalg.norm(seg.robot[a : j + 1] - seg.robot[a], axis=1)
        farthest[j] = float(moved.max())
        holds[j] = farthest[j] <= limit

    def broken(j: int) -> int | None:
        a = min(anchor_step, j)
        moved = np.linalg.norm(seg.robot[a : j + 1] - seg.robot[a], axis=1)
        hits = np.flatnonzero(moved > limit)
        return a + int(hits[0]) if hits.size else j

    return Check(
        holds,
        lambda j: f"{what}: moved {farthest[j]:.1f} m after halting (need <= {limit:.1f} m)",
        broken,
    )


@judge_rule("stop", aliases=("halt", "freeze"))
def stop_rule(clause: ClauseContext) -> Check:
    """stop: within ``stop_grace`` (2 s) of the clause's start the robot halts, and from
    then on stays within ``stop_distance`` (0.5 m) of where it halted.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(3.0), np.array([[0.0, 0], [0.2, 0], [1.0, 0]]),
    ...               Thresholds(stop_grace=0.0))
    >>> check = stop_rule(ClauseContext("stop", "stop", None, None, seg))
    >>> check.holds.tolist(), check.broken_at(2)
    ([True, True, False], 2)
    """
    limits = clause.thresholds
    return _stays_near(clause, limits.stop_distance, "stop", limits.stop_grace)


def _stayed_inside(inside: np.ndarray) -> np.ndarray:
    """Per step: inside now, and inside at every step since first entering."""
    entered = np.logical_or.accumulate(inside)
    left = np.logical_or.accumulate(entered & ~inside)
    return inside & ~left


@judge_rule("wait", aliases=("stay", "remain"))
def wait_rule(clause: ClauseContext) -> Check:
    """wait for P [at L], wait at L, or a bare wait (see the module docstring).

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(4.0), np.zeros((4, 2)), Thresholds())
    >>> bob = np.array([[6.0, 0], [4, 0], [1.5, 0], [1.5, 0]])
    >>> wait_rule(ClauseContext("wait", "wait", "for", "bob", seg, person="bob",
    ...                         track=bob)).holds.tolist()
    [False, False, True, True]
    """
    limits, seg = clause.thresholds, clause.segment
    if clause.person is None:
        if clause.region is None:
            if clause.landmark:
                return clause.fail(
                    f"landmark {clause.landmark!r} names no place, object or person"
                    f"{clause.unknown}",
                    0,
                )
            return stop_rule(clause)
        inside = clause.region.inside(seg.robot)
        stayed = _stayed_inside(inside)
        name = clause.region.name

        def broken_place(j: int) -> int | None:
            entered = np.flatnonzero(inside[: j + 1])
            if not entered.size:
                return j
            gone = np.flatnonzero(~inside[entered[0] : j + 1])
            return int(entered[0] + gone[0]) if gone.size else j

        return Check(
            stayed,
            lambda j: (
                f"waiting inside {name!r}"
                if stayed[j]
                else (
                    f"left {name!r} after reaching it"
                    if inside[: j + 1].any()
                    else f"never reached {name!r}"
                )
            ),
            broken_place,
        )
    dist = clause.distance()
    came = np.flatnonzero(dist <= limits.wait_arrive_distance)
    if not came.size:
        return clause.fail(
            f"the person never came within {limits.wait_arrive_distance:.1f} m of the robot"
        )
    arrive = int(came[0])
    place = clause.destination
    if place is None:
        moved = np.linalg.norm(seg.robot[: arrive + 1] - seg.robot[0], axis=1)
        away = np.flatnonzero(moved > limits.wait_stay_distance)
        ok, why = (
            not away.size,
            (
                f"moved {moved.max():.1f} m before the person came (need <= "
                f"{limits.wait_stay_distance:.1f} m)"
            ),
        )
        bad = int(away[0]) if away.size else None
    else:
        stayed = _stayed_inside(place.inside(seg.robot[: arrive + 1]))
        ok = bool(stayed[-1])
        entered = np.flatnonzero(place.inside(seg.robot[: arrive + 1]))
        why = (
            f"not inside {place.name!r} when the person came"
            if not entered.size
            else f"left {place.name!r} before the person came"
        )
        gone = np.flatnonzero(~stayed[entered[0] :]) if entered.size else np.array([])
        bad = int(entered[0] + gone[0]) if entered.size and gone.size else arrive
    holds = (np.arange(seg.size) >= arrive) & ok

    def explain(j: int) -> str:
        if not ok:
            return why
        if j < arrive:
            return "the person had not come yet"
        return f"waited until the person came within {dist[arrive]:.1f} m"

    return Check(holds, explain, lambda j: (bad if bad is not None else j) if not ok else j)


@judge_rule("return", aliases=("come back", "go back", "get back"))
def return_rule(clause: ClauseContext) -> Check:
    """come back / return [to L | to P] (see the module docstring).

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(3.0), np.array([[5.0, 0], [2, 0], [1, 0]]), Thresholds())
    >>> back = return_rule(ClauseContext("return", "come", "back", None, seg,
    ...                                  robot_start=np.zeros(2)))
    >>> back.holds.tolist(), back.explain(2)
    ([False, False, True], 'ended 1.0 m from where it started (need <= 1.5 m)')
    """
    limits, seg = clause.thresholds, clause.segment
    if clause.landmark and clause.person is None:
        if clause.region is None:
            return clause.fail(
                f"landmark {clause.landmark!r} names no place, object or person{clause.unknown}",
                0,
            )
        return relation_check("to", clause.region, seg)
    if clause.track is not None:
        goal, what = clause.track, "the person"
    elif clause.speaker is not None:
        goal, what = clause.speaker, "the speaker"
    else:
        start = clause.robot_start if clause.robot_start is not None else seg.robot[0]
        goal, what = np.broadcast_to(start, seg.robot.shape), "where it started"
    gap = np.linalg.norm(seg.robot - goal, axis=1)
    gap = np.where(np.isnan(gap), np.inf, gap)
    need = limits.return_distance
    return Check(gap <= need, lambda j: f"ended {gap[j]:.1f} m from {what} (need <= {need:.1f} m)")


@judge_rule("come")
def come_rule(clause: ClauseContext) -> Check:
    """come: ``come back`` is :func:`return_rule`, ``come with P`` is follow, else go.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(2.0), np.array([[3.0, 0], [0.5, 0]]), Thresholds())
    >>> come_rule(ClauseContext("come", "come", "back", None, seg,
    ...                         robot_start=np.zeros(2))).ok_at_end
    True
    """
    if clause.relation == "back":
        return return_rule(clause)
    if clause.relation == "with" and clause.track is not None:
        return follow_rule(clause)
    return go_rule(clause)
