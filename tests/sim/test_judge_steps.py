"""The steps a compound verdict reports are steps of the whole run, for every clause.

Every robot track here is built step by step: the robot *jumps* between a spot outside every
place, (0, 0), and a spot inside one, so the first step inside each place is known by
construction, not computed. Layout (_sim_helpers.world_places): kitchen [10,12]x[-1,1],
lounge [-12,-10]x[-1,1]. Steps are DT = 0.5 s apart, so step s is at t = s / 2 s.
"""

from __future__ import annotations

import numpy as np
from _sim_helpers import DT, sdc, world_places

from factorgraph_nl.sim.judge import Motion, judge

PLACES = world_places()
OUTSIDE, KITCHEN, LOUNGE = (0.0, 0.0), (11.0, 0.0), (-11.0, 0.0)
TO_KITCHEN = sdc("go", "to", "the kitchen")
TO_LOUNGE = sdc("go", "to", "the lounge")


def track(*stays: tuple[tuple[float, float], int]) -> np.ndarray:
    """The robot at each (spot, number of steps) in turn."""
    return np.concatenate([np.repeat([spot], steps, axis=0) for spot, steps in stays])


def judged(robot: np.ndarray, *sdcs: dict, people: dict | None = None):
    motion = Motion(np.arange(len(robot)) * DT, robot, people or {})
    return judge(motion, list(sdcs), PLACES)


def held(number: int, clause: str, step: int) -> str:
    """The summary's words for clause ``number`` (counted from 1, as users read it)."""
    return f"clause {number} {clause} held from step {step} (t={step * DT:.1f} s)"


def test_two_clauses_report_steps_of_the_run() -> None:
    # steps 0-9 in the lounge (before the kitchen: must not count for clause 1), 10-29
    # outside, 30-59 in the kitchen, 60-99 outside, 100-129 in the lounge.
    robot = track((LOUNGE, 10), (OUTSIDE, 20), (KITCHEN, 30), (OUTSIDE, 40), (LOUNGE, 30))
    verdict = judged(robot, TO_KITCHEN, TO_LOUNGE)
    assert verdict.ok, verdict.summary
    first, second = verdict.clauses
    assert (first.start_step, first.satisfied_step) == (0, 30)
    assert (second.start_step, second.satisfied_step) == (30, 100)
    assert verdict.summary == "obeyed: " + "; ".join(
        [held(1, "go to 'the kitchen'", 30), held(2, "go to 'the lounge'", 100)]
    )


def test_three_clauses_report_steps_of_the_run() -> None:
    # kitchen 10-19, lounge 30-39, kitchen again 50-59 (the end); outside in between.
    robot = track(
        (OUTSIDE, 10), (KITCHEN, 10), (OUTSIDE, 10), (LOUNGE, 10), (OUTSIDE, 10), (KITCHEN, 10)
    )
    verdict = judged(robot, TO_KITCHEN, TO_LOUNGE, TO_KITCHEN)
    assert verdict.ok, verdict.summary
    steps = [(c.start_step, c.satisfied_step) for c in verdict.clauses]
    # clause 2 starts when clause 1 was first satisfied (30), so the kitchen at 10-19 does
    # not count: its first step inside is 50
    assert steps == [(0, 10), (10, 30), (30, 50)]
    assert verdict.summary == "obeyed: " + "; ".join(
        [
            held(1, "go to 'the kitchen'", 10),
            held(2, "go to 'the lounge'", 30),
            held(3, "go to 'the kitchen'", 50),
        ]
    )


def test_the_last_clause_seen_only_before_its_start_fails() -> None:
    # lounge at 0-9, kitchen from 20 to the end: "kitchen, then lounge" never sees the lounge
    robot = track((LOUNGE, 10), (OUTSIDE, 10), (KITCHEN, 20))
    verdict = judged(robot, TO_KITCHEN, TO_LOUNGE)
    assert not verdict.ok
    assert [(c.ok, c.start_step, c.satisfied_step) for c in verdict.clauses] == [
        (True, 0, 20),
        (False, 20, None),
    ]
    assert verdict.summary.startswith("not obeyed: clause 2 go to 'the lounge': ")


def test_a_final_meet_reports_the_step_of_the_run() -> None:
    # bob stands at (0, 10). The robot: outside (0, 0) for 10 steps, kitchen 10-29, then at
    # (0, 9), 1 m from bob, from step 30. "Go to the kitchen, then meet bob": the meet starts
    # at step 10 (11.0 m away > 3 m) and first holds (d <= 1.5 m) at step 30.
    robot = track((OUTSIDE, 10), (KITCHEN, 20), ((0.0, 9.0), 20))
    bob = np.repeat([[0.0, 10.0]], len(robot), axis=0)
    verdict = judged(robot, TO_KITCHEN, sdc("meet", None, "bob"), people={"bob": bob})
    assert verdict.ok, verdict.summary
    assert [(c.start_step, c.satisfied_step) for c in verdict.clauses] == [(0, 10), (10, 30)]
    assert verdict.summary == "obeyed: " + "; ".join(
        [held(1, "go to 'the kitchen'", 10), held(2, "meet 'bob'", 30)]
    )


def test_a_standing_avoid_holds_from_its_start_and_the_next_clause_starts_there() -> None:
    # "Avoid bob and go to the lounge": bob stays at (30, 30), far from everything; the
    # avoid starts the go at its own start (0); the lounge is first entered at step 25.
    robot = track((OUTSIDE, 25), (LOUNGE, 15))
    bob = np.repeat([[30.0, 30.0]], len(robot), axis=0)
    verdict = judged(robot, sdc("avoid", None, "bob"), TO_LOUNGE, people={"bob": bob})
    assert verdict.ok, verdict.summary
    assert [(c.start_step, c.satisfied_step) for c in verdict.clauses] == [(0, 0), (0, 25)]
    assert verdict.summary == "obeyed: " + "; ".join(
        [held(1, "avoid 'bob'", 0), held(2, "go to 'the lounge'", 25)]
    )


def test_a_broken_standing_avoid_has_no_satisfied_step() -> None:
    # bob stands 1 m from the robot's start: the avoid never holds
    robot = track((OUTSIDE, 25), (LOUNGE, 15))
    bob = np.repeat([[1.0, 0.0]], len(robot), axis=0)
    verdict = judged(robot, sdc("avoid", None, "bob"), TO_LOUNGE, people={"bob": bob})
    assert not verdict.ok
    assert (verdict.clauses[0].ok, verdict.clauses[0].satisfied_step) == (False, None)
    assert verdict.summary.startswith("not obeyed: clause 1 avoid 'bob': ")
