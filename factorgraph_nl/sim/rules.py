"""The judge's numbers (:class:`Thresholds`), the segment a rule judges, and the go relations.

Every rule looks at one *segment* of the run: the steps from the clause's start step ``s``
to the end of the trace. It returns a :class:`Check` whose ``holds[j]`` says whether the
clause is satisfied if the segment is taken to end at local step ``j`` (global step
``s + j``), and an ``explain(j)`` that says why (or why not) in a few words. The judge then
takes "first satisfied" as the first ``j`` where ``holds`` is true, and the verdict of the
last clause from ``holds[-1]`` (the real end of the run).

Relations beyond to/towards/away from/past/through (documented in :data:`RELATION_RULES`):

- ``into``, ``in``, ``at``, ``inside``, ``onto`` and a missing relation with a landmark:
  like ``to``.
- ``out of``: starts inside L, ends outside it.  ``from``: starts within ``near_distance``
  of L, ends outside it.
- ``near``, ``by``, ``next to``, ``beside``, ``close to``: ends within ``near_distance`` (2 m).
- ``along``, ``down``, ``up``: at least ``along_length`` (5 m) of the path lies within
  ``along_distance`` (0.5 m) of L (so crossing a 2 m wide hall is not going down it).
- ``across``: starts outside L, enters it and ends outside it on the other side (the straight
  line from the start to the end crosses L).
- ``around``: the robot's bearing from L's centre turns by at least ``around_angle`` (180°)
  and it ends outside L.
- ``within``, ``until``, ``on``: like ``to``.  ``beyond``: like ``past``.  ``via``: the path
  enters L.  ``out``: like ``out of``.  ``outside``: ends outside L.
- no relation and no landmark ("go", "move"): the robot moves at least ``move_distance`` (1 m).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from factorgraph_nl.sim.regions import Region

__all__ = ["RELATION_RULES", "Check", "Segment", "Thresholds", "relation_check"]


@dataclass(frozen=True)
class Thresholds:
    """Every number the judge uses; a scenario's ``judge:`` mapping may override any of them.

    Examples
    --------
    >>> Thresholds().follow_keep_fraction
    0.75
    >>> Thresholds(avoid_distance=3.0).avoid_distance
    3.0
    """

    follow_acquire_time: float = 30.0  # s: follow must come within acquire distance this soon
    follow_acquire_distance: float = 4.0  # m
    follow_keep_distance: float = 4.0  # m, on at least keep_fraction of the steps
    follow_keep_fraction: float = 0.75
    follow_end_distance: float = 3.0  # m, at the end
    meet_start_distance: float = 3.0  # m: strictly farther than this at the start
    meet_end_distance: float = 1.5  # m, at the end
    avoid_distance: float = 2.5  # m, at every step
    bring_pickup_distance: float = 1.5  # m, at some step
    towards_fraction: float = 0.5  # final centre distance at most this times the initial
    away_distance: float = 5.0  # m farther at the end than at the start
    past_distance: float = 3.0  # m: comes this close, and ends this far beyond
    near_distance: float = 2.0  # m
    along_distance: float = 0.5  # m
    along_length: float = 5.0  # m of path within along_distance of L
    around_angle: float = float(np.pi)  # rad of bearing turned around L's centre
    move_distance: float = 1.0  # m, for a bare "go"/"move"
    object_radius: float = 1.5  # m: disc around an object that lies in no place
    person_radius: float = 1.5  # m: a person as a "to"/"towards" landmark is this disc
    stop_speed: float = 0.1  # m/s: a person at least this fast walks, slower has stopped
    contact_distance: float = 0.45  # m between centres: closer is touching (any person)
    follow_behind_offset: float = 0.3  # m: robot's offset along the person's heading, at most
    follow_behind_fraction: float = 0.7  # of the person's walking steps, at least
    heading_window: float = 0.5  # s each side: a person's heading and speed from displacement
    wait_arrive_distance: float = 2.0  # m: the awaited person has arrived this close
    wait_stay_distance: float = 1.0  # m: "wait for P" with no place: stays this near its start
    stop_distance: float = 0.5  # m: "stop": the robot stays this near where it halted
    stop_grace: float = 2.0  # s: "stop": it halts this soon after the clause begins
    return_distance: float = 1.5  # m: "come back": ends this near its start (or the speaker)


@dataclass(frozen=True)
class Segment:
    """The steps ``start .. T-1`` of a run: times (n,), robot (n, 2) and the thresholds.

    Examples
    --------
    >>> seg = Segment(3, np.arange(3.0), np.zeros((3, 2)), Thresholds())
    >>> seg.size
    3
    """

    start: int
    t: np.ndarray
    robot: np.ndarray
    thresholds: Thresholds

    @property
    def size(self) -> int:
        """The number of steps in the segment.

        Examples
        --------
        >>> Segment(0, np.arange(4.0), np.zeros((4, 2)), Thresholds()).size
        4
        """
        return len(self.t)

    def path_length(self) -> np.ndarray:
        """Cumulative robot path length (m) at each step of the segment, starting at 0.

        Examples
        --------
        >>> robot = np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]])
        >>> Segment(0, np.arange(3.0), robot, Thresholds()).path_length().tolist()
        [0.0, 5.0, 6.0]
        """
        hops = np.linalg.norm(np.diff(self.robot, axis=0), axis=1)
        return np.concatenate([[0.0], np.cumsum(hops)])


@dataclass(frozen=True)
class Check:
    """A rule's answer: ``holds`` (n,) per candidate end step, ``explain(j)`` in words, and
    ``broken(j)``: the local step at which the rule broke when the clause ends at ``j`` and
    does not hold (default ``j`` itself: it was not yet satisfied at the end).

    Examples
    --------
    >>> c = Check(np.array([False, True]), lambda j: f"end {j}")
    >>> c.first(), c.explain(1), c.broken_at(0), c.broken_at(1)
    (1, 'end 1', 0, None)
    """

    holds: np.ndarray
    explain: Callable[[int], str]
    broken: Callable[[int], int | None] | None = None

    @property
    def ok_at_end(self) -> bool:
        """Whether the clause holds when its part of the run ends with the run.

        Examples
        --------
        >>> Check(np.array([True, False]), str).ok_at_end
        False
        """
        return bool(self.holds[-1])

    def broken_at(self, j: int) -> int | None:
        """The local step at which the rule broke, judged at end ``j`` (``None`` if it held).

        Examples
        --------
        >>> Check(np.array([False, False]), str, lambda j: 0).broken_at(1)
        0
        """
        if bool(self.holds[j]):
            return None
        step = j if self.broken is None else self.broken(j)
        return j if step is None else int(step)

    def first(self) -> int | None:
        """The first local step at which the clause holds, or ``None``.

        Examples
        --------
        >>> Check(np.zeros(3, dtype=bool), str).first() is None
        True
        """
        hits = np.flatnonzero(self.holds)
        return int(hits[0]) if hits.size else None


def _metres(value: float) -> str:
    return "absent" if not np.isfinite(value) else f"{value:.1f} m"


def _to(seg: Segment, region: Region) -> Check:
    inside = region.inside(seg.robot)
    dist = region.distance(seg.robot)

    def explain(j: int) -> str:
        return (
            f"robot inside {region.name!r}"
            if inside[j]
            else f"robot {_metres(dist[j])} outside {region.name!r}"
        )

    return Check(inside, explain)


def _towards(seg: Segment, region: Region) -> Check:
    inside = region.inside(seg.robot)
    centre = region.centre_distance(seg.robot)
    limit = seg.thresholds.towards_fraction * centre[0]
    holds = inside | (centre <= limit)

    def explain(j: int) -> str:
        return f"centre distance {_metres(centre[0])} -> {_metres(centre[j])} (need <= {limit:.1f})"

    return Check(holds, explain)


def _away(seg: Segment, region: Region) -> Check:
    dist = region.distance(seg.robot)
    need = dist[0] + seg.thresholds.away_distance
    holds = dist >= need

    def explain(j: int) -> str:
        return f"distance {_metres(dist[0])} -> {_metres(dist[j])} (need >= {need:.1f} m)"

    return Check(holds, explain)


def _past(seg: Segment, region: Region) -> Check:
    limit = seg.thresholds.past_distance
    dist = region.distance(seg.robot)
    closest = np.minimum.accumulate(dist)
    centre = region.centre(seg.robot)
    travel = seg.robot - seg.robot[0]
    # "Beyond": the start and the end lie on opposite sides of L's centre along the travel.
    start_side = np.einsum("ij,ij->i", seg.robot[0] - centre, travel)
    end_side = np.einsum("ij,ij->i", seg.robot - centre, travel)
    holds = (closest <= limit) & (dist >= limit) & (start_side < 0) & (end_side > 0)

    def explain(j: int) -> str:
        side = "beyond" if start_side[j] < 0 < end_side[j] else "not beyond"
        return f"closest {_metres(closest[j])}, ends {_metres(dist[j])} away, {side} it"

    return Check(holds, explain)


def _through(seg: Segment, region: Region) -> Check:
    # Through: in and out again on the far side. Where the robot left is at least half the
    # region's narrower side from where it came in; back out the way it came is not through.
    inside = region.inside(seg.robot)
    entered = np.logical_or.accumulate(inside)
    steps = np.arange(len(inside))
    came_in = seg.robot[max(int(np.argmax(inside)) - 1, 0)]
    last_in = np.maximum.accumulate(np.where(inside, steps, -1))
    left_at = seg.robot[np.minimum(last_in + 1, len(inside) - 1)]
    across = np.linalg.norm(left_at - came_in, axis=1)
    needed = 0.5 * region.width
    crossed = entered & ~inside & (across >= needed)

    def explain(j: int) -> str:
        if not entered[j]:
            return f"never entered {region.name!r}"
        if inside[j]:
            return f"entered {region.name!r}, ends inside"
        return (
            f"entered {region.name!r} and left it {across[j]:.1f} m from where it came in "
            f"(need >= {needed:.1f} m: across it)"
        )

    return Check(crossed, explain)


def _out_of(seg: Segment, region: Region) -> Check:
    inside = region.inside(seg.robot)

    def explain(j: int) -> str:
        start = "starts inside" if inside[0] else "starts outside"
        return f"{start} {region.name!r}, ends {'inside' if inside[j] else 'outside'}"

    return Check(inside[0] & ~inside, explain)


def _from(seg: Segment, region: Region) -> Check:
    inside = region.inside(seg.robot)
    dist = region.distance(seg.robot)
    near_start = dist[0] <= seg.thresholds.near_distance

    def explain(j: int) -> str:
        return f"starts {_metres(dist[0])} from {region.name!r}, ends {_metres(dist[j])} away"

    return Check(near_start & ~inside, explain)


def _near(seg: Segment, region: Region) -> Check:
    dist = region.distance(seg.robot)
    limit = seg.thresholds.near_distance

    def explain(j: int) -> str:
        return f"ends {_metres(dist[j])} from {region.name!r} (need <= {limit:.1f} m)"

    return Check(dist <= limit, explain)


def _along(seg: Segment, region: Region) -> Check:
    close = region.distance(seg.robot) <= seg.thresholds.along_distance
    hops = np.linalg.norm(np.diff(seg.robot, axis=0), axis=1)
    near_length = np.concatenate([[0.0], np.cumsum(hops * (close[1:] & close[:-1]))])
    need = seg.thresholds.along_length

    def explain(j: int) -> str:
        return f"{near_length[j]:.1f} m of path along {region.name!r} (need >= {need:.1f} m)"

    return Check(near_length >= need, explain)


def _across(seg: Segment, region: Region) -> Check:
    through = _through(seg, region)
    # "The other side": the straight line from the start to the end also crosses L.
    fractions = np.linspace(0.0, 1.0, 41)[1:-1]
    chords = seg.robot[0] + (seg.robot - seg.robot[0])[:, None, :] * fractions[None, :, None]
    crosses = region.inside(chords.reshape(-1, 2)).reshape(seg.size, -1).any(axis=1)

    def explain(j: int) -> str:
        side = "the other side" if crosses[j] else "the same side"
        return f"{through.explain(j)}, on {side}"

    return Check(through.holds & crosses & ~region.inside(seg.robot[:1])[0], explain)


def _around(seg: Segment, region: Region) -> Check:
    offset = seg.robot - region.centre(seg.robot)
    bearing = np.unwrap(np.arctan2(offset[:, 1], offset[:, 0]))
    turned = np.abs(bearing - bearing[0])
    turned = np.where(np.isnan(turned), 0.0, turned)
    inside = region.inside(seg.robot)
    need = seg.thresholds.around_angle

    def explain(j: int) -> str:
        degrees = np.degrees(turned[j])
        return f"turned {degrees:.0f} deg around {region.name!r} (need >= {np.degrees(need):.0f})"

    return Check((turned >= need) & ~inside, explain)


def _via(seg: Segment, region: Region) -> Check:
    entered = np.logical_or.accumulate(region.inside(seg.robot))
    return Check(
        entered, lambda j: f"{'entered' if entered[j] else 'never entered'} {region.name!r}"
    )


def _outside(seg: Segment, region: Region) -> Check:
    inside = region.inside(seg.robot)
    return Check(~inside, lambda j: f"ends {'inside' if inside[j] else 'outside'} {region.name!r}")


#: Relation name -> rule; every name the judge understands for a ``go`` clause.
RELATION_RULES: dict[str, Callable[[Segment, Region], Check]] = {
    "to": _to,
    "into": _to,
    "in": _to,
    "at": _to,
    "inside": _to,
    "onto": _to,
    "towards": _towards,
    "toward": _towards,
    "away from": _away,
    "past": _past,
    "through": _through,
    "out of": _out_of,
    "from": _from,
    "near": _near,
    "by": _near,
    "next to": _near,
    "beside": _near,
    "close to": _near,
    "along": _along,
    "down": _along,
    "up": _along,
    "across": _across,
    "around": _around,
    "beyond": _past,
    "via": _via,
    "within": _to,
    "until": _to,
    "on": _to,
    "out": _out_of,
    "outside": _outside,
}


def relation_check(relation: str | None, region: Region | None, seg: Segment) -> Check:
    """The ``go`` rule for one relation (``None`` with a landmark means ``to``).

    Examples
    --------
    >>> seg = Segment(0, np.arange(3.0), np.array([[0.0, 0], [1, 0], [2, 0]]), Thresholds())
    >>> relation_check("to", Region.disc("spot", (2.0, 0.0), 0.5), seg).holds.tolist()
    [False, False, True]
    >>> relation_check(None, None, seg).holds.tolist()
    [False, True, True]
    """
    if region is None:
        moved = seg.path_length()
        need = seg.thresholds.move_distance
        return Check(moved >= need, lambda j: f"moved {moved[j]:.1f} m (need >= {need:.1f} m)")
    rule = RELATION_RULES[relation or "to"]
    return rule(seg, region)
