"""The judge's follow / meet / avoid / bring rules and compound commands, on hand-made tracks.

Every track is built leg by leg (_sim_helpers.path, steps of 0.5 s); the expected verdicts
follow from the judge's numbers (docs/judge.md) worked out by hand in the comments.
"""

from __future__ import annotations

import numpy as np
from _sim_helpers import DT, pad, path, sdc, world_places

from factorgraph_nl.sim.judge import Motion, judge
from factorgraph_nl.sim.trace import Grounding

PLACES = world_places()


def run(robot, person, *sdcs, groundings=None, extra=None):
    n = max(len(robot), len(person))
    people = {"visitor": pad(person, n), **(extra or {})}
    motion = Motion(np.arange(n) * DT, pad(robot, n), people)
    return judge(motion, list(sdcs), PLACES, groundings=groundings)


FOLLOW = sdc("follow", None, "the visitor")


# -- follow ------------------------------------------------------------------------------------
def test_follow_passes_trailing_two_metres_behind() -> None:
    person = path((20, 0, 20))  # 1 m/s, stops at x=20 at t=20 s
    robot = path((18, 0, 20), (18.5, 0, 2), start=(-2, 0))  # 2 m behind, then 1.5 m
    verdict = run(robot, pad(person, 65), FOLLOW)
    assert verdict.ok, verdict.summary


def test_follow_fails_when_the_end_is_too_far() -> None:
    person = path((20, 0, 20))
    robot = path((16.5, 0, 20), start=(-3.5, 0))  # 3.5 m behind all along: end d = 3.5 > 3
    verdict = run(robot, person, FOLLOW)
    assert not verdict.ok and "ended 3.5 m from the person" in verdict.clauses[0].reason


def test_follow_catches_up_while_the_person_still_walks() -> None:
    person = pad(path((20, 0, 20)), 130)  # 1 m/s from x=0, stops at x=20 at t=20
    # 6 m behind until t=10 (x=4), then 1.5 m/s: the gap closes 0.5 m/s, 4 m at t=14 (x=10),
    # 1.5 m at t=19 (x=17.5), then walks on to x=18.5 by t=20: caught up before the stop
    in_time = path((4, 0, 10), (17.5, 0, 9), (18.5, 0, 1), start=(-6, 0))
    assert run(in_time, person, FOLLOW).ok, run(in_time, person, FOLLOW).summary
    # 6 m behind until the person stops at t=20, then closes: caught up only after the stop
    after_stop = path((14, 0, 20), (18, 0, 4), start=(-6, 0))
    verdict = run(after_stop, person, FOLLOW)
    assert not verdict.ok and "before they stopped walking" in verdict.clauses[0].reason


def test_follow_acquisition_within_thirty_seconds_of_a_standing_person() -> None:
    person = np.repeat([[20.0, 0.0]], 130, axis=0)  # never walks
    # 1 m/s from x=-20: within 4 m (x >= 16) at t=36 s: too late
    too_late = path((18, 0, 38), start=(-20, 0))
    verdict = run(too_late, person, FOLLOW)
    assert not verdict.ok and "within 30 s" in verdict.clauses[0].reason
    # from x=0: within 4 m at t=16 s, ends 2 m away
    assert run(path((18, 0, 18)), person, FOLLOW).ok


def test_follow_needs_seventy_five_percent_of_steps_within_four_metres() -> None:
    person = path((40, 0, 40))  # 81 steps, walking the whole time
    t = np.arange(len(person)) * DT

    def robot(gap_start: float, gap_end: float) -> np.ndarray:
        # 2 m behind, but 6 m behind for gap_start <= t < gap_end
        behind = np.where((t >= gap_start) & (t < gap_end), 6.0, 2.0)
        return person - np.stack([behind, 0 * behind], axis=1)

    # 6 m behind for 20 of the 40 s: 40/81 steps out -> 51% within: fails
    verdict = run(robot(10, 30), person, FOLLOW)
    assert not verdict.ok and "51%" in verdict.clauses[0].reason
    # 6 m behind for 5 s: 10 of 81 steps out -> 88% within: passes
    assert run(robot(10, 15), person, FOLLOW).ok


def test_follow_to_a_place_needs_the_robot_inside() -> None:
    # the visitor walks into the kitchen [10,12]; the robot follows 1.5 m behind
    person = path((11.5, 0, 11.5))
    inside = path((10.0, 0, 11.5), start=(-1.5, 0))  # ends at x=10, inside
    outside = path((9.5, 0, 11.5), start=(-2.0, 0))  # ends at 9.5: d = 2 but outside
    split = [FOLLOW, sdc(None, "to", "the kitchen")]  # "Follow the visitor | to the kitchen"
    assert run(inside, person, *split).ok
    verdict = run(outside, person, *split)
    assert not verdict.ok and "not inside 'kitchen'" in verdict.clauses[0].reason
    assert verdict.clauses[0].sdcs == (0, 1)
    # one SDC "follow ... to the kitchen" with the person implicit works the same
    assert run(inside, person, sdc("follow", "to", "the kitchen")).ok


# -- meet --------------------------------------------------------------------------------------
MEET = sdc("meet", None, "the visitor")


def test_meet_starts_far_and_ends_close() -> None:
    person = np.repeat([[10.0, 0.0]], 21, axis=0)
    assert run(path((9, 0, 10)), person, MEET).ok  # 10 m -> 1 m
    verdict = run(path((9, 0, 10), start=(8, 0)), person, MEET)  # starts 2 m away
    assert not verdict.ok and "already 2.0 m from the person" in verdict.clauses[0].reason
    assert not run(path((8, 0, 10)), person, MEET).ok  # ends 2 m away


def test_meet_at_a_place() -> None:
    person = np.repeat([[11.5, 0.0]], 23, axis=0)  # waiting in the kitchen
    split = [MEET, sdc(None, "at", "the kitchen")]
    assert run(path((10.5, 0, 11)), person, *split).ok
    elsewhere = np.repeat([[20.0, 0.0]], 41, axis=0)  # waiting outside the kitchen
    assert not run(path((19, 0, 20)), elsewhere, *split).ok


# -- avoid -------------------------------------------------------------------------------------
AVOID = sdc("avoid", None, "the visitor")


def test_avoid_keeps_two_and_a_half_metres() -> None:
    person = path((0, 0, 10), start=(10, 0))  # walks at 1 m/s to where the robot stands
    stays = path((0, 0, 10))
    verdict = run(stays, person, AVOID)
    assert not verdict.ok and "came within" in verdict.clauses[0].reason
    dodges = path((0, 4, 4), (0, 4, 6))  # steps 4 m aside: d >= 4 throughout
    assert run(dodges, person, AVOID).ok


def test_avoid_with_a_destination_clause_must_also_reach_it() -> None:
    person = path((0, 0, 10), start=(10, 0))
    to_lounge = path((-11, 0, 11))  # walks away to the lounge, 1 m/s: d grows from 10
    assert run(to_lounge, person, AVOID, sdc("go", "to", "the lounge")).ok
    short = path((-8, 0, 11))
    verdict = run(short, person, AVOID, sdc("go", "to", "the lounge"))
    assert verdict.clauses[0].ok and not verdict.clauses[1].ok and not verdict.ok
    # the avoid holds over the destination clause too: passing the person fails it
    through = path((11, 0, 11), start=(0, 0))  # walks into the visitor's way
    person2 = np.repeat([[5.0, 0.0]], 23, axis=0)
    verdict = run(through, person2, AVOID, sdc("go", "to", "the kitchen"))
    assert not verdict.clauses[0].ok and verdict.clauses[1].ok


# -- bring -------------------------------------------------------------------------------------
def test_bring_approaches_then_both_end_in_the_place() -> None:
    bring = [sdc("bring", None, "the visitor"), sdc(None, "to", "the big room")]
    person = np.vstack([np.repeat([[10.0, 0.0]], 20, axis=0), path((34, 0, 24), start=(10, 0))])
    robot = np.vstack([path((9, 0, 9.5)), path((33, 0, 24), start=(9, 0))[1:]])
    verdict = run(robot, person, *bring)
    assert verdict.ok, verdict.summary
    # robot ends in L alone: the visitor stays where they were
    alone = np.repeat([[10.0, 0.0]], len(robot), axis=0)
    verdict = run(robot, alone, *bring)
    assert not verdict.ok and "person outside 'big room'" in verdict.clauses[0].reason
    # both end in L (10 x 10 m) without ever coming within 1.5 m
    apart_robot, apart_person = path((31, 4, 31)), path((39, -4, 39), start=(5, -4))
    verdict = run(apart_robot, apart_person, *bring)
    assert not verdict.ok and "never came within 1.5 m" in verdict.clauses[0].reason


def test_bring_synonyms_and_missing_destination() -> None:
    person = np.vstack([np.repeat([[10.0, 0.0]], 20, axis=0), path((34, 0, 24), start=(10, 0))])
    robot = np.vstack([path((9, 0, 9.5)), path((33, 0, 24), start=(9, 0))[1:]])
    for verb in ("escort", "take", "lead"):
        assert run(
            robot, person, sdc(verb, None, "the visitor"), sdc(None, "to", "the big room")
        ).ok
    # no destination ("fetch the visitor"): collecting means ending within 1.5 m of them
    assert run(robot, person, sdc("fetch", None, "the visitor")).ok  # ends 1 m apart
    verdict = run(robot, np.repeat([[10.0, 0.0]], len(robot), axis=0), sdc("bring", None, "him"))
    assert not verdict.ok and "no destination" in verdict.clauses[0].reason


def test_bring_to_me_ends_near_the_speaker() -> None:
    person = np.vstack([np.repeat([[10.0, 0.0]], 20, axis=0), path((34, 0, 24), start=(10, 0))])
    robot = np.vstack([path((9, 0, 9.5)), path((33, 0, 24), start=(9, 0))[1:]])
    n = len(robot)
    near_end = np.repeat([[33.5, 1.2]], n, axis=0)  # the speaker waits 1.3 m from both
    far_away = np.repeat([[0.0, 20.0]], n, axis=0)
    commands = [sdc("bring", None, "the visitor"), sdc(None, "to", "me")]
    for speaker, expected in ((near_end, True), (far_away, False)):
        people = {"visitor": pad(person, n), "ann": speaker}
        motion = Motion(np.arange(n) * DT, robot, people)
        assert judge(motion, commands, PLACES, speaker="ann").ok is expected


def test_a_later_clause_sees_the_person_where_they_are_then() -> None:
    # "Go to the kitchen, then go to the visitor": the visitor walks from (-10, -4) to (-10, 8)
    # over the whole 35 s run; the second clause (from step 20) must compare the robot's step
    # 20 + j with the visitor's step 20 + j, not j: at the end that is (-10, 8), 1 m away,
    # where the visitor's step 50 is (-10, 4.6), 2.4 m away.
    robot = path((11, 0, 11), (-10, 7, 24))
    person = path((-10, 8, 35), start=(-10, -4))
    commands = [sdc("go", "to", "the kitchen"), sdc("go", "to", "the visitor")]
    verdict = run(robot, person, *commands)
    assert verdict.ok, verdict.summary  # ends 1 m from the visitor's final place


# -- compound ----------------------------------------------------------------------------------
def test_compound_clauses_hold_in_order() -> None:
    nobody = np.repeat([[50.0, 50.0]], 200, axis=0)
    commands = [sdc("go", "to", "the kitchen"), sdc("go", "to", "the lounge")]
    kitchen_then_lounge = path((11, 0, 11), (-11, 0, 22))
    verdict = run(kitchen_then_lounge, nobody, *commands)
    assert verdict.ok, verdict.summary
    assert verdict.clauses[1].start_step == verdict.clauses[0].satisfied_step == 20
    # lounge first, then the kitchen: the second clause was satisfied before the first
    lounge_then_kitchen = path((-11, 0, 11), (11, 0, 22))
    verdict = run(lounge_then_kitchen, nobody, *commands)
    assert verdict.clauses[0].ok and not verdict.clauses[1].ok and not verdict.ok
    # lounge, kitchen, lounge again: both hold
    assert run(path((-11, 0, 11), (11, 0, 22), (-11, 0, 22)), nobody, *commands).ok


def test_compound_later_clause_not_reached_when_an_earlier_fails() -> None:
    nobody = np.repeat([[50.0, 50.0]], 200, axis=0)
    verdict = run(path((-11, 0, 11)), nobody, sdc("go", "to", "the kitchen"), FOLLOW)
    assert not verdict.clauses[0].ok
    assert "not reached" in verdict.clauses[1].reason


def test_follow_then_go_starts_the_go_after_the_person_stops() -> None:
    person = path((20, 0, 20))  # stops at t=20 s, step 40
    robot = path((18, 0, 20), (18.5, 0, 1), (-11, 0, 30), start=(-2, 0))
    commands = [FOLLOW, sdc("go", "to", "the lounge")]
    verdict = run(robot, pad(person, len(robot)), *commands)
    assert verdict.ok, verdict.summary
    assert verdict.clauses[0].satisfied_step >= 40


def test_person_grounding_picks_the_named_person() -> None:
    person = np.repeat([[10.0, 0.0]], 21, axis=0)
    other = np.repeat([[-10.0, 0.0]], 21, axis=0)
    meet = sdc("meet", None, "the person")
    grounding = [Grounding(0, "person", "nurse")]
    # two people: the grounding says which; meeting the visitor is not meeting the nurse
    verdict = run(path((9, 0, 10)), person, meet, groundings=grounding, extra={"nurse": other})
    assert not verdict.ok
    verdict = run(path((-9, 0, 10)), person, meet, groundings=grounding, extra={"nurse": other})
    assert verdict.ok


def test_vanished_person_is_infinitely_far() -> None:
    person = np.repeat([[3.0, 0.0]], 21, axis=0)
    person[5:] = np.nan  # vanishes at step 5
    robot = np.repeat([[0.0, 0.0]], 21, axis=0)
    verdict = run(robot, person, FOLLOW)
    assert not verdict.ok  # at the end the person is absent: d = inf > 3
    person2 = np.repeat([[10.0, 0.0]], 21, axis=0)
    person2[2:] = np.nan
    assert run(robot, person2, AVOID).ok


def test_a_crowd_does_not_make_the_person_described_ambiguous() -> None:
    # "Follow the new student": the one person the scene has besides a crowd's bystanders.
    # Bystanders cannot be named or described, so "the new student" is still that person.
    person = path((20, 0, 20))
    robot = path((18, 0, 20), (18.5, 0, 2), start=(-2, 0))
    crowd = {f"bystander_{k}": np.tile([0.0, 30.0 + k], (len(robot), 1)) for k in (1, 2)}
    follow = sdc("follow", None, "the new student")
    n = len(robot)
    people = {"student": pad(pad(person, 65), n), **crowd}
    motion = Motion(np.arange(n) * DT, pad(robot, n), people)
    verdict = judge(motion, [follow], PLACES)
    assert verdict.ok, verdict.summary
    # a second person the command could mean is still ambiguous
    people["tutor"] = np.tile([0.0, -30.0], (n, 1))
    verdict = judge(Motion(np.arange(n) * DT, pad(robot, n), people), [follow], PLACES)
    assert not verdict.ok and "no person for" in verdict.clauses[0].reason
