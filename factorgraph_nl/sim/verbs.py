"""The judge's rules for the verbs whose landmark is a person: follow, meet, avoid, bring.

Each takes a :class:`~factorgraph_nl.sim.rules.Segment`, the person's track over the same
steps (NaN where absent: absent counts as infinitely far) and an optional destination
region, and returns a :class:`~factorgraph_nl.sim.rules.Check` (see that module for what
``holds[j]`` means). The rules are DESIGN.md §6 word for word; where §6 leaves a choice the
docstring says what was chosen.
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.sim.regions import Region
from factorgraph_nl.sim.rules import Check, Segment

__all__ = ["avoid_check", "bring_check", "follow_check", "meet_check", "stop_step"]


def _distance(seg: Segment, person: np.ndarray) -> np.ndarray:
    gap = np.linalg.norm(seg.robot - person, axis=1)
    return np.where(np.isnan(gap), np.inf, gap)


def _destination(seg: Segment, destination: Region | None) -> tuple[np.ndarray, str]:
    if destination is None:
        return np.ones(seg.size, dtype=bool), ""
    return destination.inside(seg.robot), f" and robot inside {destination.name!r}"


def stop_step(seg: Segment, person: np.ndarray) -> int:
    """The local step at which the person came to rest for good (0 if they never moved).

    A person moves at step ``i`` when their speed from ``i-1`` to ``i`` exceeds
    ``thresholds.stop_speed``; they stop at the step after their last move. A person still
    walking at the end of the run "stops" at its last step.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Thresholds
    >>> seg = Segment(0, np.arange(4.0), np.zeros((4, 2)), Thresholds())
    >>> stop_step(seg, np.array([[0.0, 0], [1, 0], [2, 0], [2, 0]]))
    2
    """
    hops = np.linalg.norm(np.diff(person, axis=0), axis=1)
    speed = hops / np.maximum(np.diff(seg.t), 1e-9)
    moving = np.flatnonzero(np.nan_to_num(speed, nan=0.0) > seg.thresholds.stop_speed)
    return int(moving[-1] + 1) if moving.size else 0


def follow_check(seg: Segment, person: np.ndarray, destination: Region | None = None) -> Check:
    """follow P [to L]: within 30 s the robot comes within 4 m of P (acquisition); from then
    until P stops, d <= 4 m on at least 75% of the steps; at the end d <= 3 m (and the robot
    is inside L when given).

    The end may not come before P stops (a follow lasts as long as P walks); when P stops
    before the robot acquires them, the 75% window is the acquisition step alone.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Thresholds
    >>> t = np.arange(5.0)
    >>> person = np.array([[2.0, 0], [3, 0], [4, 0], [5, 0], [5, 0]])
    >>> seg = Segment(0, t, person - [1.0, 0.0], Thresholds())
    >>> follow_check(seg, person).holds.tolist()
    [False, False, False, True, True]
    """
    limits = seg.thresholds
    dist = _distance(seg, person)
    close = np.flatnonzero(dist <= limits.follow_acquire_distance)
    acquired = close.size > 0 and seg.t[close[0]] - seg.t[0] <= limits.follow_acquire_time
    inside, where = _destination(seg, destination)
    if not acquired:
        reason = (
            "never came within "
            if close.size == 0
            else f"first came within {limits.follow_acquire_distance:.1f} m only after "
            f"{seg.t[close[0]] - seg.t[0]:.0f} s, not within {limits.follow_acquire_time:.0f} s of "
        )
        if close.size == 0:
            reason += f"{limits.follow_acquire_distance:.1f} m of the person"
        else:
            reason += "the start"
        return Check(np.zeros(seg.size, dtype=bool), lambda j: reason)
    start = int(close[0])
    stop = max(stop_step(seg, person), start)
    kept = float(np.mean(dist[start : stop + 1] <= limits.follow_keep_distance))
    holds = (
        (np.arange(seg.size) >= stop)
        & (kept >= limits.follow_keep_fraction)
        & (dist <= limits.follow_end_distance)
        & inside
    )

    def explain(j: int) -> str:
        return (
            f"within {limits.follow_keep_distance:.1f} m on {kept:.0%} of steps while the person "
            f"walked (need {limits.follow_keep_fraction:.0%}); end distance {dist[j]:.1f} m "
            f"(need <= {limits.follow_end_distance:.1f}){where}" + ("" if inside[j] else " not met")
        )

    return Check(holds, explain)


def meet_check(seg: Segment, person: np.ndarray, destination: Region | None = None) -> Check:
    """meet P [at L]: d > 3 m at the start, d <= 1.5 m at the end (robot inside L when given).

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Thresholds
    >>> robot = np.array([[0.0, 0], [2, 0], [4, 0]])
    >>> seg = Segment(0, np.arange(3.0), robot, Thresholds())
    >>> meet_check(seg, np.array([[5.0, 0]] * 3)).holds.tolist()
    [False, False, True]
    """
    limits = seg.thresholds
    dist = _distance(seg, person)
    far_at_start = dist[0] > limits.meet_start_distance
    inside, where = _destination(seg, destination)
    holds = far_at_start & (dist <= limits.meet_end_distance) & inside

    def explain(j: int) -> str:
        start = f"start distance {dist[0]:.1f} m (need > {limits.meet_start_distance:.1f})"
        end = f"end distance {dist[j]:.1f} m (need <= {limits.meet_end_distance:.1f})"
        return f"{start}, {end}{where}" + ("" if inside[j] else " not met")

    return Check(holds, explain)


def avoid_check(seg: Segment, person: np.ndarray, destination: Region | None = None) -> Check:
    """avoid P: d >= 2.5 m at every step so far (and the robot inside L when given).

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Thresholds
    >>> seg = Segment(0, np.arange(3.0), np.zeros((3, 2)), Thresholds())
    >>> avoid_check(seg, np.array([[5.0, 0], [2, 0], [5, 0]])).holds.tolist()
    [True, False, False]
    """
    limits = seg.thresholds
    dist = _distance(seg, person)
    closest = np.minimum.accumulate(dist)
    inside, where = _destination(seg, destination)
    holds = (closest >= limits.avoid_distance) & inside

    def explain(j: int) -> str:
        first = np.flatnonzero(dist[: j + 1] < limits.avoid_distance)
        came = (
            f"came within {dist[first[0]]:.1f} m at t={seg.t[first[0]]:.1f} s"
            if first.size
            else f"closest {closest[j]:.1f} m"
        )
        return f"{came} (need >= {limits.avoid_distance:.1f} m){where}" + (
            "" if inside[j] else " not met"
        )

    return Check(holds, explain)


def bring_check(seg: Segment, person: np.ndarray, destination: Region | None) -> Check:
    """bring P to L: some step so far has d <= 1.5 m; at the end robot and P are inside L.

    Without a destination ("fetch the visitor and bring him to L", whose first clause has
    none) bring means collecting P: the robot is within 1.5 m of P at the end.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Thresholds
    >>> room = Region.disc("room", (10.0, 0.0), 2.0)
    >>> robot = np.array([[0.0, 0], [4, 0], [10, 0]])
    >>> person = np.array([[5.0, 0], [5, 0], [9, 0]])
    >>> seg = Segment(0, np.arange(3.0), robot, Thresholds())
    >>> bring_check(seg, person, room).holds.tolist()
    [False, False, True]
    """
    limits = seg.thresholds
    dist = _distance(seg, person)
    if destination is None:
        near = dist <= limits.bring_pickup_distance
        return Check(
            near,
            lambda j: (
                f"no destination: end distance {dist[j]:.1f} m to the person "
                f"(need <= {limits.bring_pickup_distance:.1f} to have collected them)"
            ),
        )
    picked = np.logical_or.accumulate(dist <= limits.bring_pickup_distance)
    robot_in = destination.inside(seg.robot)
    person_in = destination.inside(np.nan_to_num(person, nan=np.inf))

    def explain(j: int) -> str:
        pick = "reached the person" if picked[j] else "never came within"
        pick += f" {limits.bring_pickup_distance:.1f} m" if not picked[j] else ""
        return (
            f"{pick}; robot {'inside' if robot_in[j] else 'outside'} and person "
            f"{'inside' if person_in[j] else 'outside'} {destination.name!r}"
        )

    return Check(picked & robot_in & person_in, explain)
