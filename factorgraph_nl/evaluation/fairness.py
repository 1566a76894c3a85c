"""Is a scenario a fair test? Its null robots fail it, and nobody starts within 1 m.

A scenario belongs in a corpus only if the null robots that misread its command
(:mod:`factorgraph_nl.evaluation.null_robots`) fail it, on its clauses: a null robot that
fails only because it touched someone still shows the clauses could be passed by doing the
wrong thing, so contact does not count here. And the robot and the people start at least
1 m apart (centre to centre), so that a run does not begin with a contact.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from itertools import combinations
from typing import Any

import numpy as np

__all__ = ["START_GAP", "fairness_problems", "gold_of_command"]

#: Robot and people start at least this far apart (m, centre to centre).
START_GAP = 1.0


def gold_of_command(command: str) -> list[dict[str, Any]]:
    """Gold SDCs from the parser, verbs normalised as the judge reads them (for scenarios
    that are in no corpus and so have no hand-written gold).

    Examples
    --------
    >>> [s["verb"] for s in gold_of_command("Escort the visitor to the kitchen.")]
    ['bring', None]
    """
    from factorgraph_nl.language.parser import parse_command
    from factorgraph_nl.sim.clauses import normalise_verb

    gold = []
    for sdc in parse_command(command).sdcs:
        data = sdc.to_json()
        verb = data.get("verb")
        if verb is not None:
            verb = normalise_verb(verb, relation=data.get("relation"))
        gold.append(
            {"verb": verb, "relation": data.get("relation"), "landmark": data.get("landmark")}
        )
    return gold


def fairness_problems(
    scenario: Any,
    world: Any,
    expected: Sequence[Mapping[str, Any]],
    verbs: Sequence[str],
) -> list[str]:
    """Why a scenario is not a fair test (empty when it is).

    Examples
    --------
    >>> from factorgraph_nl.evaluation.corpus import load_corpus
    >>> entry = next(e for e in load_corpus() if e.id == "go_copy_room")
    >>> scenario = entry.load()
    >>> fairness_problems(scenario, scenario.load_world(), entry.expected, entry.verbs)
    []
    """
    from factorgraph_nl.evaluation.null_robots import must_fail, null_robot_names, run_null_robot

    problems = []
    starts = {"robot": np.asarray(scenario.resolve(scenario.robot_at, world), float)}
    for person in scenario.people:
        starts[person.name] = np.asarray(scenario.resolve(person.at, world), float)
    for (a, xa), (b, xb) in combinations(starts.items(), 2):
        gap = float(np.linalg.norm(xa - xb))
        if gap < START_GAP:
            problems.append(f"{a} and {b} start {gap:.2f} m apart (need >= {START_GAP:.1f} m)")
    for robot in null_robot_names():
        if not must_fail(robot, verbs):
            continue
        _, verdict = run_null_robot(robot, scenario, world, expected)
        if verdict.clauses and all(c.ok is True for c in verdict.clauses):
            problems.append(f"null robot {robot!r} passes: {verdict.summary[:200]}")
    return problems
