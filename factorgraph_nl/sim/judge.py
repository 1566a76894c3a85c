"""Did the run obey the command? The judge of DESIGN.md §6, applied to a trace.

The judge needs only what a trace file holds: the SDCs as ``fgnl parse --json`` prints them,
the robot's and people's positions per step, and the landmark groundings. Places come from
the places file of the trace's map, or are passed in: the trace records the map but not the
places file, so a run whose scenario has its own ``places:`` file must be judged with it
(``judge(trace, places=path)``).

How clauses are read:

- The verb is the SDC's lemma, normalised to one of the five verbs (``escort`` -> bring,
  ``walk`` -> go, see :func:`normalise_verb`); a missing verb is ``go``.
- A clause without a verb whose relation is a destination (to, into, in, at, ...) right
  after a follow/meet/avoid/bring clause is that clause's ``to L``/``at L``: "Follow the
  person | to the kitchen" is one clause, as §6 writes it.
- Landmarks resolve through the trace's groundings: a place by name; an object by name (or
  class) to the place that contains it, else a disc of ``object_radius`` (1.5 m) around it;
  a person to their track. Without a grounding the landmark text is looked up ("the
  kitchen" -> place ``kitchen``; "me" -> the ``speaker``; "the person"/"him" -> the only
  person in the run, or the only one besides the speaker).
- follow/meet/avoid/bring whose landmark is not a person use the only person in the run,
  and a place landmark with a destination relation becomes the destination.
- A person landmark for a ``go`` relation, or as a destination ("bring him to me"), is a
  disc of ``person_radius`` (1.5 m) around them, moving with them.

Compound commands: clause k is judged on the steps from the step at which clause k-1 was
*first satisfied*: the first step e such that clause k-1 holds on the steps from its own
start to e, taken as the end (for "go to L": the first step inside L; for "meet P": the first
step within 1.5 m after starting more than 3 m away; for "follow P": the first step, not
before P stops, at which the end conditions hold). Every clause but the last passes when it
is first satisfied at some step; the last one must hold at the end of the run. An ``avoid P``
clause without a destination is a constraint on the whole rest of the run: it starts the next
clause at its own start and must hold to the end.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from factorgraph_nl.sim.clauses import (
    DESTINATION_RELATIONS,
    JUDGED_VERBS,
    VERB_SYNONYMS,
    Clause,
    group_clauses,
    normalise_verb,
)
from factorgraph_nl.sim.landmarks import Landmarks
from factorgraph_nl.sim.rules import RELATION_RULES, Check, Segment, Thresholds, relation_check
from factorgraph_nl.sim.trace import Grounding, Trace
from factorgraph_nl.sim.verbs import avoid_check, bring_check, follow_check, meet_check

__all__ = [
    "JUDGED_VERBS",
    "VERB_SYNONYMS",
    "ClauseResult",
    "Motion",
    "Thresholds",
    "Verdict",
    "judge",
    "normalise_verb",
]


@dataclass(frozen=True)
class Motion:
    """A run as arrays: times (T,), robot (T, 2), people name -> (T, 2) (NaN when absent).

    Examples
    --------
    >>> m = Motion(np.arange(2.0), np.zeros((2, 2)), {"bob": np.ones((2, 2))})
    >>> m.size
    2
    """

    t: np.ndarray
    robot: np.ndarray
    people: Mapping[str, np.ndarray] = field(default_factory=dict)

    @classmethod
    def from_trace(cls, trace: Trace) -> Motion:
        """The arrays of a :class:`~factorgraph_nl.sim.trace.Trace`.

        Examples
        --------
        >>> from factorgraph_nl.sim.trace import TraceStep
        >>> trace = Trace("Go.", (), "willow", 0.1, "completed", (TraceStep(0.0, (1.0, 2.0)),))
        >>> Motion.from_trace(trace).robot.tolist()
        [[1.0, 2.0]]
        """
        return cls(trace.times(), trace.robot_xy(), trace.people_xy())

    @property
    def size(self) -> int:
        """The number of steps.

        Examples
        --------
        >>> Motion(np.arange(3.0), np.zeros((3, 2))).size
        3
        """
        return len(self.t)


@dataclass(frozen=True)
class ClauseResult:
    """The verdict on one clause: which SDCs it covers, whether it held, why, and when.

    ``start_step`` is where its part of the run begins; ``satisfied_step`` the first step at
    which it held (``None`` if never).

    Examples
    --------
    >>> ClauseResult(0, (0,), "go", "to", "the kitchen", True, "robot inside 'kitchen'", 0, 9).ok
    True
    """

    index: int
    sdcs: tuple[int, ...]
    verb: str
    relation: str | None
    landmark: str | None
    ok: bool
    reason: str
    start_step: int | None
    satisfied_step: int | None
    destination: str | None = None

    def describe(self) -> str:
        """The clause in words: ``follow 'the person' to 'the kitchen'``.

        Examples
        --------
        >>> ClauseResult(0, (0, 1), "follow", None, "the person", True, "", 0, 5,
        ...              destination="to 'the kitchen'").describe()
        "follow 'the person' to 'the kitchen'"
        """
        words = [self.verb]
        if self.relation:
            words.append(self.relation)
        if self.landmark:
            words.append(repr(self.landmark))
        if self.destination:
            words.append(self.destination)
        return " ".join(words)


@dataclass(frozen=True)
class Verdict:
    """Whether the whole command was obeyed, clause by clause, with a one-line summary.

    Examples
    --------
    >>> Verdict(False, (), "not obeyed: no clauses to judge").ok
    False
    """

    ok: bool
    clauses: tuple[ClauseResult, ...]
    summary: str


def _check(
    clause: Clause, verb: str, seg: Segment, lm: Landmarks, motion: Motion, unknown: str = ""
) -> Check:
    """``unknown`` is added to the reason when a landmark names nothing (where it looked)."""
    th = seg.thresholds
    k = clause.sdcs[0]

    def fail(reason: str) -> Check:
        return Check(np.zeros(seg.size, dtype=bool), lambda j: reason)

    if verb not in JUDGED_VERBS:
        return fail(f"verb {clause.lemma!r} is none of {', '.join(JUDGED_VERBS)}")
    if verb == "go":
        if clause.relation is not None and clause.relation not in RELATION_RULES:
            return fail(f"unknown relation {clause.relation!r}")
        region = lm.region(k, clause.landmark, th) if clause.landmark else None
        region = None if region is None else region.from_step(seg.start)
        if clause.landmark and region is None:
            return fail(f"landmark {clause.landmark!r} names no place, object or person{unknown}")
        return relation_check(clause.relation, region, seg)
    person = lm.person(k, clause.landmark) or lm.sole_person()
    if person is None or person not in motion.people:
        return fail(f"no person for {clause.landmark!r} among {sorted(motion.people)}")
    destination = None
    target = clause.destination
    if (
        target is None
        and clause.relation in DESTINATION_RELATIONS
        and lm.person(k, clause.landmark) is None
    ):
        target = (k, clause.relation, clause.landmark)
    if target is not None:
        destination = lm.region(target[0], target[2], th)
        if destination is None:
            return fail(f"destination {target[2]!r} names no place, object or person{unknown}")
        destination = destination.from_step(seg.start)  # "bring him to me": a moving disc
    track = motion.people[person][seg.start :]
    rule = {"follow": follow_check, "meet": meet_check, "avoid": avoid_check}.get(verb)
    return bring_check(seg, track, destination) if rule is None else rule(seg, track, destination)


def judge(
    trace: Trace | Motion,
    sdcs: Sequence[Mapping[str, Any]] | None = None,
    places: Any = None,
    *,
    groundings: Sequence[Grounding] | None = None,
    thresholds: Thresholds | None = None,
    speaker: str | None = None,
) -> Verdict:
    """Judge a run against its SDCs (DESIGN.md §6); see the module docstring for the rules.

    Parameters
    ----------
    trace : Trace or Motion
        The run. A :class:`Motion` (plain arrays) needs ``sdcs`` (and ``groundings``).
    sdcs : sequence of dict, optional
        SDCs as ``fgnl parse --json`` prints them; default the trace's.
    places : Places, World, mapping name -> Place, or path of a places file, optional
        Where landmark names resolve. Default (for a trace): the places file of the trace's
        map (the built-in map's, or ``NAME.places.yaml`` beside a map ``NAME.yaml``). The
        trace records the map but not the places file, so a trace recorded with a scenario's
        own places file (its ``places:`` field) must be judged with that places file; a
        landmark the map's places do not know then fails with a reason that says so.
    groundings : sequence of Grounding, optional
        Default the trace's.
    thresholds : Thresholds, optional
        The numbers of §6; a scenario's ``judge:`` mapping gives these.
    speaker : str, optional
        The person "me" refers to (the scenario's ``speaker: true``), for landmarks without
        a grounding.

    Raises
    ------
    PlacesError
        ``places`` is a path to a missing or malformed places file.

    Examples
    --------
    >>> from factorgraph_nl.sim.regions import Region
    >>> kitchen = Region.disc("kitchen", (10.0, 0.0), 2.0)   # anything with contains/distance
    >>> t = np.arange(11.0)
    >>> motion = Motion(t, np.stack([t, 0 * t], axis=1))
    >>> go = [{"figure": "you", "verb": "go", "relation": "to", "landmark": "the kitchen"}]
    >>> verdict = judge(motion, go, {"kitchen": kitchen})
    >>> verdict.ok, verdict.clauses[0].satisfied_step
    (True, 8)
    >>> verdict.summary
    "obeyed: clause 0 go to 'the kitchen' held from step 8 (t=8.0 s)"

    A saved run on willow whose scenario renamed the kitchen "galley" in its own places file:

    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> from factorgraph_nl.sim.trace import Trace, TraceStep
    >>> folder = Path(tempfile.mkdtemp())
    >>> galley = folder / "galley.places.yaml"
    >>> _ = galley.write_text("{schema: factorgraph_nl/places@1, places: "
    ...                       "[{name: galley, center: [38.6, 13.0], radius: 2.0}]}")
    >>> to_galley = ({"figure": "you", "verb": "go", "relation": "to", "landmark": "the galley"},)
    >>> steps = tuple(TraceStep(0.1 * k, (30.0 + k, 13.0)) for k in range(10))
    >>> run = Trace("Go to the galley.", to_galley, "willow", 0.1, "completed", steps)
    >>> judge(run, places=galley).summary
    "obeyed: clause 0 go to 'the galley' held from step 7 (t=0.7 s)"
    >>> judge(run).summary  # doctest: +ELLIPSIS
    "not obeyed: ... names no place, object or person in the places of map 'willow' (...); fix: ..."
    >>> shutil.rmtree(folder)
    """
    th = thresholds or Thresholds()
    unknown = ""  # said when a landmark names nothing: only if the places were not chosen
    if isinstance(places, str | os.PathLike):
        from factorgraph_nl.world.places_file import load_places

        places = load_places(places)  # PlacesError (exit 2) for a missing or bad file
    if isinstance(trace, Trace):
        motion = Motion.from_trace(trace)
        sdcs = trace.sdcs if sdcs is None else sdcs
        groundings = trace.groundings if groundings is None else groundings
        if places is None:
            places, unknown = _map_places(trace.map)
    else:
        motion = trace
    landmarks = Landmarks(motion, places, groundings or (), speaker)
    clauses = group_clauses(sdcs or ())
    results: list[ClauseResult] = []
    start: int | None = 0
    for number, clause in enumerate(clauses):
        final = number == len(clauses) - 1
        person_object = landmarks.person(clause.sdcs[0], clause.landmark) is not None
        verb = normalise_verb(clause.lemma, person_object=person_object, relation=clause.relation)
        relation, landmark, destination = clause.relation, clause.landmark, None
        if clause.destination is not None:
            destination = f"{clause.destination[1]} {clause.destination[2]!r}"
        if start is None:
            results.append(
                ClauseResult(
                    number,
                    tuple(clause.sdcs),
                    verb,
                    relation,
                    landmark,
                    False,
                    "not reached: an earlier clause was never satisfied",
                    None,
                    None,
                    destination,
                )
            )
            continue
        seg = Segment(start, motion.t[start:], motion.robot[start:], th)
        check = _check(clause, verb, seg, landmarks, motion, unknown)
        first = check.first()
        if verb == "avoid" and clause.destination is None and not final:
            ok, at, reason, next_start = (
                bool(check.holds[-1]),
                start,
                check.explain(seg.size - 1),
                start,
            )
        elif final:
            # ``first`` counts from the segment's start; the verdict reports steps of the run
            ok, at, reason, next_start = (
                bool(check.holds[-1]),
                None if first is None else start + first,
                check.explain(seg.size - 1),
                None,
            )
        else:
            ok = first is not None
            reason = check.explain(first if first is not None else seg.size - 1)
            at = next_start = None if first is None else start + first
        results.append(
            ClauseResult(
                number,
                tuple(clause.sdcs),
                verb,
                relation,
                landmark,
                ok,
                reason,
                start,
                at if ok else None,
                destination,
            )
        )
        constraint = verb == "avoid" and clause.destination is None and not final
        start = next_start if ok or constraint else None
    return _verdict(tuple(results), motion)


_FIX = (
    "fix: a trace recorded with a scenario's own places file must be judged with it: "
    "judge(trace, places=that file)"
)


def _map_places(map_name: str) -> tuple[Any, str]:
    """The places file of a map (built-in name or YAML path), and what to add to the reason
    of a landmark they do not know. Only the places file is read: no roadmap is needed."""
    from factorgraph_nl.world import default_places_path
    from factorgraph_nl.world.places_file import load_places

    text = str(map_name)
    path = default_places_path(text)
    try:
        places = load_places(path) if path is not None else None
    except Exception:  # unreadable: place landmarks fail with a reason instead of a crash
        places = None
    if places is None:
        return None, f" (map {text!r} has no places file the judge could read); {_FIX}"
    names = places.names()
    shown = ", ".join(names[:6]) + (f", ... {len(names)} places" if len(names) > 6 else "")
    return places, f" in the places of map {text!r} ({shown}); {_FIX}"


def _verdict(results: tuple[ClauseResult, ...], motion: Motion) -> Verdict:
    if not results:
        return Verdict(False, results, "not obeyed: no clauses to judge")
    ok = all(r.ok for r in results)
    if ok:
        parts = []
        for r in results:
            step = r.satisfied_step if r.satisfied_step is not None else r.start_step or 0
            parts.append(
                f"clause {r.index} {r.describe()} held from step {step} (t={motion.t[step]:.1f} s)"
            )
        return Verdict(True, results, "obeyed: " + "; ".join(parts))
    bad = next(r for r in results if not r.ok)
    return Verdict(False, results, f"not obeyed: clause {bad.index} {bad.describe()}: {bad.reason}")
