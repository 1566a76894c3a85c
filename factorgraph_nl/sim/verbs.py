"""The judge's rules for go, meet, avoid and bring, declared with :func:`judge_rule`.

Each rule takes a :class:`~factorgraph_nl.sim.judge_rules.ClauseContext` and returns a
:class:`~factorgraph_nl.sim.rules.Check` (see :mod:`factorgraph_nl.sim.rules` for what
``holds[j]`` means). Follow is in :mod:`factorgraph_nl.sim.follow`; wait, stop and come back
in :mod:`factorgraph_nl.sim.staying`.
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.sim.judge_rules import ClauseContext, judge_rule
from factorgraph_nl.sim.rules import RELATION_RULES, Check, relation_check

__all__ = ["avoid_rule", "bring_rule", "go_rule", "meet_rule"]


@judge_rule("go")
def go_rule(clause: ClauseContext) -> Check:
    """go / move [relation L]: the relation's rule (see
    :data:`~factorgraph_nl.sim.rules.RELATION_RULES`); with no landmark, the robot moves at
    least ``move_distance``.

    Examples
    --------
    >>> from factorgraph_nl.sim.regions import Region
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(3.0), np.array([[0.0, 0], [1, 0], [2, 0]]), Thresholds())
    >>> spot = Region.disc("spot", (2.0, 0.0), 0.5)
    >>> go_rule(ClauseContext("go", "go", "to", "the spot", seg, region=spot)).holds.tolist()
    [False, False, True]
    """
    if clause.relation is not None and clause.relation not in RELATION_RULES:
        return clause.fail(f"unknown relation {clause.relation!r}", 0)
    if clause.landmark and clause.region is None:
        return clause.fail(
            f"landmark {clause.landmark!r} names no place, object or person{clause.unknown}", 0
        )
    return relation_check(clause.relation, clause.region, clause.segment)


@judge_rule("meet", person=True)
def meet_rule(clause: ClauseContext) -> Check:
    """meet P [at L]: farther than ``meet_start_distance`` (3 m) at the start, within
    ``meet_end_distance`` (1.5 m) at the end, and inside L when given.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(3.0), np.array([[0.0, 0], [2, 0], [4, 0]]), Thresholds())
    >>> meet_rule(ClauseContext("meet", "meet", None, "bob", seg,
    ...                         track=np.array([[5.0, 0]] * 3))).holds.tolist()
    [False, False, True]
    """
    limits = clause.thresholds
    dist = clause.distance()
    far_at_start = dist[0] > limits.meet_start_distance
    inside, where = clause.inside_destination()
    holds = far_at_start & (dist <= limits.meet_end_distance) & inside

    def explain(j: int) -> str:
        if not far_at_start:
            return (
                f"already {dist[0]:.1f} m from the person at the start "
                f"(need more than {limits.meet_start_distance:.1f} m)"
            )
        end = f"ended {dist[j]:.1f} m from the person (need <= {limits.meet_end_distance:.1f} m)"
        return end + ("" if not where else f", robot{where}" + ("" if inside[j] else ": no"))

    return Check(holds, explain, lambda j: 0 if not far_at_start else j)


@judge_rule("avoid", person=True, standing=True)
def avoid_rule(clause: ClauseContext) -> Check:
    """avoid P: at least ``avoid_distance`` (2.5 m) from P at every step so far (and the
    robot inside L when given). Without a destination it is a standing order: the judge
    holds it from its start to the end of the run.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(3.0), np.zeros((3, 2)), Thresholds())
    >>> check = avoid_rule(ClauseContext("avoid", "avoid", None, "bob", seg,
    ...                                  track=np.array([[5.0, 0], [2, 0], [5, 0]])))
    >>> check.holds.tolist(), check.broken_at(2)
    ([True, False, False], 1)
    """
    limits = clause.thresholds
    dist = clause.distance()
    closest = np.minimum.accumulate(dist)
    inside, where = clause.inside_destination()
    near = dist < limits.avoid_distance
    holds = (closest >= limits.avoid_distance) & inside

    def first_near(j: int) -> int | None:
        hits = np.flatnonzero(near[: j + 1])
        return int(hits[0]) if hits.size else None

    def explain(j: int) -> str:
        k = first_near(j)
        if k is not None:
            return (
                f"came within {dist[k]:.1f} m of the person at t={clause.segment.t[k]:.1f} s "
                f"(need >= {limits.avoid_distance:.1f} m)"
            )
        kept = f"kept at least {closest[j]:.1f} m from the person"
        return kept + ("" if not where else f", robot{where}" + ("" if inside[j] else ": no"))

    def broken(j: int) -> int | None:
        k = first_near(j)
        return j if k is None else k

    return Check(holds, explain, broken)


@judge_rule("bring", person=True)
def bring_rule(clause: ClauseContext) -> Check:
    """bring P to L: some step so far has the robot within ``bring_pickup_distance`` (1.5 m)
    of P, and at the end both the robot and P are inside L.

    Without a destination ("fetch the visitor", then "bring him to L" in a later clause)
    bring means collecting P: the robot is within 1.5 m of P at the end.

    Examples
    --------
    >>> from factorgraph_nl.sim.regions import Region
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> room = Region.disc("room", (10.0, 0.0), 2.0)
    >>> seg = Segment(0, np.arange(3.0), np.array([[0.0, 0], [4, 0], [10, 0]]), Thresholds())
    >>> person = np.array([[5.0, 0], [5, 0], [9, 0]])
    >>> bring_rule(ClauseContext("bring", "bring", None, "bob", seg, track=person,
    ...                          destination=room)).holds.tolist()
    [False, False, True]
    """
    limits = clause.thresholds
    dist = clause.distance()
    near = dist <= limits.bring_pickup_distance
    destination = clause.destination
    if destination is None:
        return Check(
            near,
            lambda j: (
                f"no destination: ended {dist[j]:.1f} m from the person "
                f"(need <= {limits.bring_pickup_distance:.1f} m to have collected them)"
            ),
        )
    picked = np.logical_or.accumulate(near)
    robot_in = destination.inside(clause.segment.robot)
    track = clause.track if clause.track is not None else np.full_like(clause.segment.robot, np.nan)
    person_in = destination.inside(np.nan_to_num(track, nan=np.inf))

    def explain(j: int) -> str:
        if not picked[j]:
            return f"never came within {limits.bring_pickup_distance:.1f} m of the person"
        robot = "inside" if robot_in[j] else "outside"
        person = "inside" if person_in[j] else "outside"
        return f"reached the person; robot {robot} and person {person} {destination.name!r}"

    return Check(picked & robot_in & person_in, explain)
