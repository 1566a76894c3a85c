"""The judge's rule for follow: catch up while the person walks, keep close, stay behind.

A person *walks* at a step when their speed, measured from their displacement over
``heading_window`` (0.5 s) either side of the step, is at least ``stop_speed`` (0.1 m/s);
that displacement is also their heading. They *stop* at the step after their last walking
step (the run's last step if they walk to the end; step 0 if they never walk).
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.sim.judge_rules import ClauseContext, judge_rule
from factorgraph_nl.sim.rules import Check, Segment

__all__ = ["follow_rule", "walking"]


def walking(seg: Segment, track: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per step of the segment, whether the person walks, and their unit heading (0 when not).

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Thresholds
    >>> t = np.arange(0.0, 3.0, 0.5)
    >>> track = np.array([[0.0, 0], [0, 0], [0.5, 0], [1, 0], [1, 0], [1, 0]])
    >>> seg = Segment(0, t, np.zeros((6, 2)), Thresholds(heading_window=0.5))
    >>> walks, heading = walking(seg, track)
    >>> walks.tolist(), heading[2].tolist()
    ([False, True, True, True, False, False], [1.0, 0.0])
    """
    n = seg.size
    if n < 2:
        return np.zeros(n, dtype=bool), np.zeros((n, 2))
    dt = float(np.median(np.diff(seg.t)))
    half = max(1, round(seg.thresholds.heading_window / max(dt, 1e-9)))
    index = np.arange(n)
    before, after = np.clip(index - half, 0, n - 1), np.clip(index + half, 0, n - 1)
    moved = np.nan_to_num(track[after] - track[before], nan=0.0)
    span = np.maximum(seg.t[after] - seg.t[before], 1e-9)
    length = np.linalg.norm(moved, axis=1)
    walks = length / span >= seg.thresholds.stop_speed
    heading = np.where(walks[:, None], moved / np.maximum(length, 1e-12)[:, None], 0.0)
    return walks, heading


@judge_rule("follow", person=True)
def follow_rule(clause: ClauseContext) -> Check:
    """follow P [to L].

    - *Catching up*: within ``follow_acquire_time`` (30 s) the robot comes within
      ``follow_acquire_distance`` (4 m) of P, and, when P walks at all, before P stops.
    - *Keeping close*: from then until P stops, within ``follow_keep_distance`` (4 m) on at
      least ``follow_keep_fraction`` (75%) of the steps.
    - *Behind*: on at least ``follow_behind_fraction`` (70%) of the steps of that stretch on
      which P walks, the robot's offset along P's heading is at most
      ``follow_behind_offset`` (0.3 m): a robot that leads P, or races to L, fails.
    - *The end*: not before P stops, within ``follow_end_distance`` (3 m) of P, and inside L
      when ``to L`` is given.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Thresholds
    >>> t = np.arange(0.0, 6.0)
    >>> person = np.array([[2.0, 0], [3, 0], [4, 0], [5, 0], [5, 0], [5, 0]])
    >>> seg = Segment(0, t, person - [1.0, 0.0], Thresholds())   # one metre behind
    >>> follow_rule(ClauseContext("follow", "follow", None, "bob", seg, track=person)).ok_at_end
    True
    >>> seg = Segment(0, t, person + [1.0, 0.0], Thresholds())   # one metre ahead
    >>> lead = follow_rule(ClauseContext("follow", "follow", None, "bob", seg, track=person))
    >>> lead.ok_at_end, lead.explain(5)
    (False, 'led the person: behind them on 0% of their walking steps (need 70%)')
    """
    limits, seg = clause.thresholds, clause.segment
    track = clause.track if clause.track is not None else np.full_like(seg.robot, np.nan)
    dist = clause.distance()
    walks, heading = walking(seg, track)
    ever_walks = bool(walks.any())
    stop = int(np.flatnonzero(walks)[-1] + 1) if ever_walks else 0
    stop = min(stop, seg.size - 1)
    elapsed = seg.t - seg.t[0]
    close = dist <= limits.follow_acquire_distance
    in_time = close & (elapsed <= limits.follow_acquire_time)
    if ever_walks:
        in_time &= np.arange(seg.size) < max(stop, 1)
    caught = np.flatnonzero(in_time)
    if not caught.size:
        deadline = int(np.searchsorted(elapsed, limits.follow_acquire_time, side="right")) - 1
        if ever_walks:
            deadline = min(deadline, stop)
        when = (
            "before they stopped walking"
            if ever_walks and stop <= deadline
            else f"within {limits.follow_acquire_time:.0f} s"
        )
        reason = (
            f"never caught up: not within {limits.follow_acquire_distance:.1f} m "
            f"of the person {when}"
        )
        return clause.fail(reason, max(deadline, 0))
    start = int(caught[0])
    window = slice(start, max(stop, start) + 1)
    kept = float(np.mean(dist[window] <= limits.follow_keep_distance))
    ahead = np.einsum("ij,ij->i", seg.robot - np.nan_to_num(track), heading)
    walking_steps = np.flatnonzero(walks[start : max(stop, start)]) + start
    behind_share = (
        float(np.mean(ahead[walking_steps] <= limits.follow_behind_offset))
        if walking_steps.size
        else 1.0
    )
    inside, where = clause.inside_destination()
    kept_ok = kept >= limits.follow_keep_fraction
    behind_ok = behind_share >= limits.follow_behind_fraction
    at_end = dist <= limits.follow_end_distance
    holds = (np.arange(seg.size) >= stop) & kept_ok & behind_ok & at_end & inside

    def explain(j: int) -> str:
        if not behind_ok:
            return (
                f"led the person: behind them on {behind_share:.0%} of their walking steps "
                f"(need {limits.follow_behind_fraction:.0%})"
            )
        if not kept_ok:
            return (
                f"fell behind: within {limits.follow_keep_distance:.1f} m of the person on "
                f"{kept:.0%} of the steps (need {limits.follow_keep_fraction:.0%})"
            )
        if j < stop:
            return "the person was still walking"
        if not at_end[j]:
            return (
                f"ended {dist[j]:.1f} m from the person "
                f"(need <= {limits.follow_end_distance:.1f} m)"
            )
        if not inside[j]:
            return f"robot not{where} at the end"
        return (
            f"followed from behind ({behind_share:.0%} of walking steps), ended "
            f"{dist[j]:.1f} m from the person" + (f", robot{where}" if where else "")
        )

    def broken(j: int) -> int | None:
        if not behind_ok:
            led = walking_steps[ahead[walking_steps] > limits.follow_behind_offset]
            return int(led[0]) if led.size else j
        if not kept_ok:
            far = np.flatnonzero(dist[window] > limits.follow_keep_distance)
            return start + int(far[0]) if far.size else j
        return j

    return Check(holds, explain, broken)
