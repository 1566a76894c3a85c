"""Did the run obey the command? The judge, applied to a trace.

The judge needs only what a trace file holds: the SDCs as ``fgnl parse --json`` prints them,
the robot's and people's positions per step, and the landmark groundings. Places come from
the places file of the trace's map, or are passed in: the trace records the map but not the
places file, so a run whose scenario has its own ``places:`` file must be judged with it
(``judge(trace, places=path)``).

How clauses are read:

- Nobody is touched: whatever the command, a run in which the robot's centre comes within
  ``contact_distance`` (0.45 m) of any person's centre, bystanders included, is not obeyed
  ("touched P at t"); see :mod:`factorgraph_nl.sim.contact`.
- Each clause is judged by the rule registered for its verb
  (:mod:`factorgraph_nl.sim.judge_rules`): the SDC's lemma first, then the verb it
  normalises to (``escort`` -> bring, ``walk`` -> go, see :func:`normalise_verb`); a
  missing verb is ``go``. A verb with no rule is *not judged*: the verdict's ``ok`` is
  ``None``, never ``True`` or ``False`` for it.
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
clause without a destination is a standing order: it is judged from the start of the clause
before it ("go to the kitchen while avoiding the man"; from the run's start when it comes
first) to the end of the run, and it does not hold up the clauses after it ("avoid the man,
then go to the kitchen": reach the kitchen, never within 2.5 m of him).

Every clause's verdict has a ``failed_step`` (the run's step at which its rule broke, e.g.
the first step within 2.5 m of an avoided person; ``None`` when it held or was never
reached) and a short ``reason`` in plain words.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

import factorgraph_nl.sim.staying  # declares wait, stop, return, come
import factorgraph_nl.sim.verbs  # noqa: F401  (declares go, meet, avoid, bring)
from factorgraph_nl.sim.clauses import (
    DESTINATION_RELATIONS,
    JUDGED_VERBS,
    VERB_SYNONYMS,
    Clause,
    group_clauses,
    normalise_verb,
)
from factorgraph_nl.sim.conditions import gate_for
from factorgraph_nl.sim.contact import Approach, closest_approach, first_contact
from factorgraph_nl.sim.judge_rules import ClauseContext, JudgeRule, lookup_rule, rule_names
from factorgraph_nl.sim.landmarks import Landmarks
from factorgraph_nl.sim.route_rules import clause_routes, route_context, route_rule
from factorgraph_nl.sim.rules import Check, Segment, Thresholds
from factorgraph_nl.sim.trace import Grounding, Trace
from factorgraph_nl.sim.verdict import ClauseResult, Motion, Verdict

__all__ = [
    "JUDGED_VERBS",
    "VERB_SYNONYMS",
    "Approach",
    "ClauseResult",
    "Motion",
    "Thresholds",
    "Verdict",
    "judge",
    "normalise_verb",
]


_BACK_VERBS = frozenset({"go", "come", "get", "head", "walk", "move", "turn"})


def rule_for(lemma: str | None, relation: str | None, person_object: bool) -> JudgeRule | None:
    """The judge rule of a clause's verb: by lemma, then by normalised verb (``None``: no rule).

    Examples
    --------
    >>> rule_for("escort", None, True).name, rule_for("come", "back", False).name
    ('bring', 'come')
    >>> rule_for("go", "back", False).name, rule_for("dance", None, False) is None
    ('return', True)
    """
    if lemma is None:
        return lookup_rule("go")
    key = " ".join(lemma.lower().split())
    if relation == "back" and key in _BACK_VERBS and lookup_rule(key) is None:
        return lookup_rule("return")
    if relation == "back" and key == "go":
        return lookup_rule("return")
    found = lookup_rule(key)
    if found is not None:
        return found
    return lookup_rule(normalise_verb(lemma, person_object=person_object, relation=relation))


def _context(
    clause: Clause,
    rule: JudgeRule,
    seg: Segment,
    lm: Landmarks,
    motion: Motion,
    unknown: str,
) -> ClauseContext | str:
    """What the rule sees, or why the clause cannot be judged on this run (a reason)."""
    th, k = seg.thresholds, clause.landmark_sdc
    person = lm.person(k, clause.landmark)
    named = person is not None
    if rule.person and person is None:
        person = lm.sole_person()
    if rule.person and (person is None or person not in motion.people):
        return f"no person for {clause.landmark!r} among {sorted(motion.people)}"
    region = None
    if clause.landmark and not (rule.person and not named):
        region = lm.region(k, clause.landmark, th)
        region = None if region is None else region.from_step(seg.start)
    target = clause.destination
    if target is None and rule.person and clause.relation in DESTINATION_RELATIONS and not named:
        target = (k, clause.relation, clause.landmark)
    destination = None
    if target is not None:
        destination = lm.region(target[0], target[2], th)
        if destination is None:
            return f"destination {target[2]!r} names no place, object or person{unknown}"
        destination = destination.from_step(seg.start)  # "bring him to me": a moving disc
    people = {name: track[seg.start :] for name, track in motion.people.items()}
    speaker = people.get(lm.speaker) if lm.speaker is not None else None
    return ClauseContext(
        verb=rule.name,
        lemma=clause.lemma,
        relation=clause.relation,
        landmark=clause.landmark,
        segment=seg,
        region=region,
        person=person,
        track=None if person is None else people.get(person),
        destination=destination,
        robot_start=motion.robot[0],
        speaker=speaker,
        people=people,
        unknown=unknown,
    )


def _run_rule(rule: JudgeRule, context: ClauseContext | str, seg: Segment) -> Check:
    if isinstance(context, str):
        reason = context
        return Check(np.zeros(seg.size, dtype=bool), lambda j: reason, lambda j: 0)
    try:
        check = rule.function(context)
        holds = np.asarray(check.holds, dtype=bool).reshape(-1)
        if holds.shape != (seg.size,):
            raise ValueError(f"holds has shape {holds.shape}, not ({seg.size},)")
    except Exception as err:  # a user's rule that breaks is a failed clause, not a crash
        reason = f"judge rule {rule.name!r} raised {type(err).__name__}: {err}"[:200]
        return Check(np.zeros(seg.size, dtype=bool), lambda j: reason, lambda j: 0)
    return check


def judge(
    trace: Trace | Motion,
    sdcs: Sequence[Mapping[str, Any]] | None = None,
    places: Any = None,
    *,
    groundings: Sequence[Grounding] | None = None,
    thresholds: Thresholds | None = None,
    speaker: str | None = None,
) -> Verdict:
    """Judge a run against its SDCs; see the module docstring for the rules.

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
        The judge's numbers; a scenario's ``judge:`` mapping gives these.
    speaker : str, optional
        The person "me" refers to (the scenario's ``speaker: true``), for landmarks without
        a grounding, and whom "come back" returns to.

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
    "obeyed: clause 1 go to 'the kitchen' held from step 8 (t=8.0 s)"

    Someone standing on the way is touched, whatever the command says:

    >>> bob = np.tile([5.2, 0.0], (11, 1))
    >>> judge(Motion(t, motion.robot, {"bob": bob}), go, {"kitchen": kitchen}).summary
    'not obeyed: touched bob at t=5.0 s (step 5, 0.20 m apart)'

    A verb with no judge rule is neither obeyed nor not obeyed:

    >>> dance = [{"figure": "you", "verb": "dance", "relation": None, "landmark": None}]
    >>> judge(motion, dance).ok is None
    True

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
    "obeyed: clause 1 go to 'the galley' held from step 7 (t=0.7 s)"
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
    mapped = isinstance(trace, Trace)  # route clauses are judged on the run's map
    routes = clause_routes(sdcs or (), group_clauses(sdcs or ()), landmarks, th, mapped)
    clauses = group_clauses(sdcs or ())
    results: list[ClauseResult] = []
    start: int | None = 0
    for number, clause in enumerate(clauses):
        final = number == len(clauses) - 1
        named = landmarks.person(clause.landmark_sdc, clause.landmark) is not None
        rule = route_rule(routes[number]) or rule_for(clause.lemma, clause.relation, named)
        verb = rule.name if rule is not None else " ".join((clause.lemma or "").lower().split())
        destination = None
        if clause.destination is not None:
            destination = f"{clause.destination[1]} {clause.destination[2]!r}"
        words = (number, tuple(clause.sdcs), verb, clause.relation, clause.landmark)
        if start is None:
            reason = "not reached: an earlier clause was never satisfied"
            results.append(ClauseResult(*words, False, reason, None, None, destination))
            continue
        if rule is None:
            reason = (
                f"no judge rule for verb {verb!r} (rules: {', '.join(rule_names())}); "
                f"fix: declare one with @judge_rule({verb!r}) from factorgraph_nl.sim.judge_rules"
            )
            results.append(ClauseResult(*words, None, reason, start, None, destination))
            continue  # when it ended cannot be told: the next clause starts where it did
        standing = (
            rule.standing
            and clause.destination is None
            and not (clause.relation in DESTINATION_RELATIONS and not named)
        )
        begin = start
        if standing and results and results[-1].start_step is not None:
            begin = results[-1].start_step  # "go to L while avoiding P"
        # A condition ("until Tom arrives", "when you see her"): sim/conditions.py.
        gated = landmarks.person(clause.landmark_sdc, clause.landmark)
        gate = gate_for(
            (sdcs or ())[clause.sdcs[0]].get("condition"),
            begin,
            motion,
            landmarks,
            places,
            th,
            gated or (landmarks.sole_person() if rule.person else None),
        )
        if gate.failure is not None:
            results.append(
                ClauseResult(
                    *words, False, gate.failure, begin, None, destination, gate.failed_step
                )
            )
            start = None
            continue
        begin, until = gate.begin, gate.end is not None
        seen = motion if not until else motion.until(gate.end)
        seg = Segment(begin, seen.t[begin:], seen.robot[begin:], th)
        context = _context(clause, rule, seg, landmarks, seen, unknown)
        context = route_context(
            context, routes, number, clauses, trace, landmarks, begin, ends_at_event=until
        )
        check = _run_rule(rule, context, seg)
        first = check.first()
        if standing or final or until:
            j = seg.size - 1
            ok = bool(check.holds[j])
            at = None if first is None else begin + first
            next_start = start if standing and not final else None
            if until:
                at = next_start = gate.event
        else:
            ok = first is not None
            j = first if first is not None else seg.size - 1
            at = next_start = None if first is None else begin + first
        explained = check.explain(j)
        if gate.before and gate.event is not None and ok and (at is None or at > gate.event):
            ok, explained = False, f"{explained}; but only after its condition held"
        broke = check.broken_at(j)
        results.append(
            ClauseResult(
                *words,
                ok,
                explained,
                begin,
                at if ok else None,
                destination,
                None if ok or broke is None else begin + broke,
            )
        )
        start = next_start if ok or standing else None
    closest = closest_approach(motion.t, motion.robot, motion.people)
    contact = first_contact(motion.t, motion.robot, motion.people, th.contact_distance)
    return _verdict(tuple(results), motion, closest, contact)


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


def _verdict(
    results: tuple[ClauseResult, ...],
    motion: Motion,
    closest: Approach | None = None,
    contact: Approach | None = None,
) -> Verdict:
    def done(ok: bool | None, summary: str) -> Verdict:
        return Verdict(ok, results, summary, closest, contact)

    if contact is not None:
        return done(False, f"not obeyed: {contact.describe()}")
    if not results:
        return done(False, "not obeyed: no clauses to judge")
    bad = next((r for r in results if r.ok is False), None)
    if bad is not None:
        return done(False, f"not obeyed: clause {bad.index + 1} {bad.describe()}: {bad.reason}")
    unjudged = next((r for r in results if r.ok is None), None)
    if unjudged is not None:
        return done(
            None,
            f"not judged: clause {unjudged.index + 1} {unjudged.describe()}: {unjudged.reason}",
        )
    parts = []
    for r in results:
        step = r.satisfied_step if r.satisfied_step is not None else r.start_step or 0
        parts.append(
            f"clause {r.index + 1} {r.describe()} held from step {step} (t={motion.t[step]:.1f} s)"
        )
    return done(True, "obeyed: " + "; ".join(parts))
