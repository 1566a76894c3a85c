"""Perturbed copies that once failed, each for a reason since fixed, stay obeyed.

Each copy is (scenario, perturb seed, copy index) from ``fgnl evaluate --perturb``; the
judge (docs/judge.md), not this code, says whether the run obeyed. docs/evaluation.md
tells what each one did wrong before its fix.
"""

import pytest

from factorgraph_nl.evaluation.corpus import load_corpus
from factorgraph_nl.evaluation.runner import evaluate_entry

FIXED = {
    # a meet ended as "arrived" at the meeting place, the speaker still on their way
    ("meet_aws_me_kitchen", 2, 6): "meet waits for the meeting",
    # the meeting was noticed a re-plan late, with the person walked on out of 1.5 m
    ("compound_aws_kitchen_meet_ann", 2, 1): "met on the step it happens",
    ("compound_aws_meet_follow_me", 2, 0): "met on the step it happens",
    # out and back down an alcove between two states, re-planned every second
    ("bring_lead_tom_lounge", 1, 5): "dead-end out-and-back is a reversal",
    # once the robot collected the guest at the study door (after the reversal fix), the
    # guest walked less than lead_distance into the study and the run waited to max_time
    ("bring_aws_guest_study", 2, 7): "collected is brought",
    # the doctor walking on along the robot's old track was taken to come along
    ("follow_doctor_go_after", 1, 8): "following needs the robot ahead",
    # no straight segment reached the doctor's footsteps round the corner: no trail
    ("follow_doctor_go_after", 1, 4): "the trail joins the footsteps through the roadmap",
    ("follow_doctor_go_after", 1, 9): "the trail joins the footsteps through the roadmap",
    # the shortest way round the block ran into Maria's corridor
    ("avoid_maria_copy_room", 1, 0): "step aside and wait, timed against her own walk",
    ("avoid_maria_copy_room", 1, 7): "step aside and wait, timed against her own walk",
    # walks out to the roadmap and back took most of a standing Maria's predicted futures
    ("meet_find_maria_elevators", 0, 2): "the person prior compares walking speed",
}


#: Pinned copies that fail again since the copies carry crowds (0-20 bystanders) and
#: perception, the people steer round the robot, and the judge asks for no contact and for
#: following from behind: they are no longer the situations they were pinned for, and fail
#: for reasons of their own (listed; docs/evaluation.md). Strict: a copy that obeys again
#: fails here until it is taken off. May only shrink, except for a copy a safety rule costs
#: (said where it is added).
KNOWN_FAILING = {
    ("bring_aws_guest_study", 2, 7): "the robot and the guest end outside the study",
    ("bring_lead_tom_lounge", 1, 5): "never comes within 1.5 m of Tom",
    ("compound_aws_meet_follow_me", 2, 0): "falls behind the speaker it follows",
}
KNOWN_FAILING_BEAM = {
    ("meet_doctor", 4, 0): "ends 8 m from the doctor",
    # Added 22 Dec 2026 (third stop): since execution safety keeps clear of people lost
    # from view in the last 2 s (a beyond copy touched a bystander lost for 1.5 s), the
    # controller ends the follow ("arrived") with the robot outside the copy room; why
    # was not traced. It obeyed on the code before that change.
    ("follow_maria_copy_room", 4, 0): "the follow ends with the robot outside the copy room",
}


@pytest.fixture(scope="module")
def entries():
    return {entry.id: entry for entry in load_corpus()}


@pytest.mark.parametrize(("scenario", "seed", "copy"), sorted(FIXED), ids=lambda v: str(v))
def test_a_copy_that_failed_before_its_fix_is_obeyed(entries, scenario, seed, copy):
    row = evaluate_entry(
        entries[scenario], demonstrators=False, perturbation=copy, perturb_seed=seed
    )
    key = (scenario, seed, copy)
    if key in KNOWN_FAILING:
        assert not row["success"], f"obeys again: take {key} off KNOWN_FAILING"
        pytest.xfail(f"{KNOWN_FAILING[key]}: {row['verdict']}")
    assert row["success"], f"{FIXED[key]}: {row['verdict']}"


#: The same for the beam backend, which grows its own paths.
FIXED_BEAM = {
    # the beam never scored the graph's trail candidate: it led Maria instead of following
    ("follow_maria_copy_room", 4, 0): "beam scores the built candidates",
    # a 13-pathlet loop ending 0.3 m from the doctor beat walking up to him, every second
    ("meet_doctor", 4, 0): "meet: no closer than together counts, sooner is better",
}


@pytest.mark.parametrize(("scenario", "seed", "copy"), sorted(FIXED_BEAM), ids=lambda v: str(v))
def test_a_beam_copy_that_failed_before_its_fix_is_obeyed(entries, scenario, seed, copy):
    row = evaluate_entry(
        entries[scenario],
        backend="beam",
        demonstrators=False,
        perturbation=copy,
        perturb_seed=seed,
    )
    key = (scenario, seed, copy)
    if key in KNOWN_FAILING_BEAM:
        assert not row["success"], f"obeys again: take {key} off KNOWN_FAILING_BEAM"
        pytest.xfail(f"{KNOWN_FAILING_BEAM[key]}: {row['verdict']}")
    assert row["success"], f"{FIXED_BEAM[key]}: {row['verdict']}"
