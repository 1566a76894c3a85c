"""The judge's rules on hand-made runs whose verdicts follow from the numbers.

Tracks are built leg by leg (_sim_helpers.path, steps of 0.5 s). The numbers used: contact
below 0.45 m; follow: behind = offset along the person's heading <= 0.3 m on >= 70% of their
walking steps, within 4 m on >= 75%, end within 3 m; avoid 2.5 m; wait for P: P within 2 m;
stop: within 0.5 m; come back: within 1.5 m.
"""

from __future__ import annotations

import numpy as np
import pytest
from _sim_helpers import DT, pad, path, sdc, world_places

from factorgraph_nl.sim.judge import Motion, judge
from factorgraph_nl.sim.judge_rules import JudgeRuleError, judge_rule, lookup_rule, unregister_rule
from factorgraph_nl.sim.rules import Check, Thresholds

PLACES = world_places()  # kitchen [10,12]x[-1,1], lounge [-12,-10]x[-1,1], big room [30,40]x[-5,5]


def run(robot, people, *sdcs, speaker=None, thresholds=None):
    n = max([len(robot), *(len(p) for p in people.values())])
    motion = Motion(np.arange(n) * DT, pad(robot, n), {k: pad(v, n) for k, v in people.items()})
    return judge(motion, list(sdcs), PLACES, speaker=speaker, thresholds=thresholds)


# The visitor walks from x=0 to x=11 (inside the kitchen) at 1 m/s, then stands.
VISITOR = pad(path((11, 0, 11)), 40)
FOLLOW = sdc("follow", None, "the visitor")
FOLLOW_TO_KITCHEN = (FOLLOW, sdc(None, "to", "the kitchen"))


# -- nobody is touched -------------------------------------------------------------------------
def test_touching_a_bystander_fails_whatever_the_command_and_names_who_when_and_which_step():
    robot = path((11, 0, 11))  # 1 m/s to the kitchen: obeys "go to the kitchen"
    bystander = np.repeat([[5.3, 0.0]], 23, axis=0)  # stands on the way
    verdict = run(robot, {"bob": bystander}, sdc("go", "to", "the kitchen"))
    # the robot is at x=5.0 at t=5.0 s (step 10): 0.30 m from bob, the first step below 0.45
    assert verdict.ok is False
    assert verdict.summary == "not obeyed: touched bob at t=5.0 s (step 10, 0.30 m apart)"
    assert (verdict.contact.person, verdict.contact.step) == ("bob", 10)
    assert verdict.clauses[0].ok  # the clause itself held
    # passing him 1 m to the side is fine, and the closest approach is reported
    clear = run(robot, {"bob": np.repeat([[5.0, 1.0]], 23, axis=0)}, sdc("go", "to", "the kitchen"))
    assert clear.ok and clear.contact is None
    assert clear.closest.person == "bob" and clear.closest.distance == pytest.approx(1.0)


def test_contact_distance_is_overridable():
    robot = path((11, 0, 11))
    bob = np.repeat([[5.0, 0.6]], 23, axis=0)  # 0.6 m at the closest
    assert run(robot, {"bob": bob}, sdc("go", "to", "the kitchen")).ok
    wide = Thresholds(contact_distance=0.7)
    assert not run(robot, {"bob": bob}, sdc("go", "to", "the kitchen"), thresholds=wide).ok


# -- follow ------------------------------------------------------------------------------------
def test_a_follower_one_and_a_half_metres_behind_passes():
    robot = pad(path((9.5, 0, 11), start=(-1.5, 0)), 40)  # 1.5 m behind, ends at x=9.5
    verdict = run(robot, {"visitor": VISITOR}, FOLLOW)
    assert verdict.ok, verdict.summary


def test_a_leader_on_the_persons_route_fails():
    # 1.5 m ahead on the visitor's own route, at their speed: offset along heading +1.5 m
    robot = pad(path((12.5, 0, 11), start=(1.5, 0)), 40)
    verdict = run(robot, {"visitor": VISITOR}, FOLLOW)
    assert verdict.ok is False
    assert "led the person: behind them on 0% of their walking steps" in verdict.summary
    # it broke at the first walking step (step 0: the visitor walks from the start)
    assert verdict.clauses[0].failed_step == 0


def test_a_racer_to_the_destination_fails():
    # drives to the kitchen at 1.2 m/s, arriving (x=11) before the visitor, who ends 0 m off
    robot = pad(path((11.5, 0, 11.5 / 1.2), start=(0.5, 1.0)), 40)
    verdict = run(robot, {"visitor": VISITOR}, *FOLLOW_TO_KITCHEN)
    assert verdict.ok is False and "led the person" in verdict.summary


def test_a_follower_beside_the_person_is_behind_enough():
    # 0.8 m to the side, level with them: offset along heading 0 <= 0.3
    robot = pad(path((11, 0.8, 11), start=(0, 0.8)), 40)
    verdict = run(robot, {"visitor": VISITOR}, *FOLLOW_TO_KITCHEN)
    assert verdict.ok, verdict.summary


def test_behind_on_seventy_percent_of_the_walking_steps():
    t = np.arange(len(VISITOR)) * DT
    walking_steps = 22  # steps 0..21 (t < 11 s) have the visitor walking
    for ahead_steps, expected in ((5, True), (8, False)):
        # 1 m behind, except 1 m ahead on the first `ahead_steps` steps:
        # 5 of 22 ahead -> 77% behind (passes); 8 of 22 -> 64% (fails)
        offset = np.where(np.arange(len(t)) < ahead_steps, 1.0, -1.0)
        robot = VISITOR + np.stack([offset, 0 * offset], axis=1)
        robot[-1] = robot[-2]
        verdict = run(robot, {"visitor": VISITOR}, FOLLOW)
        assert verdict.ok is expected, (ahead_steps, walking_steps, verdict.summary)


def test_following_to_the_kitchen_needs_the_robot_inside_at_the_end():
    inside = pad(path((10.2, 0, 11), start=(-0.8, 0.5)), 40)  # 0.8 m behind, ends in [10,12]
    outside = pad(path((9.0, 0, 11), start=(-2.0, 0)), 40)  # 2 m behind: ends at x=9
    assert run(inside, {"visitor": VISITOR}, *FOLLOW_TO_KITCHEN).ok
    verdict = run(outside, {"visitor": VISITOR}, *FOLLOW_TO_KITCHEN)
    assert verdict.ok is False and "not inside 'kitchen'" in verdict.summary


# -- avoid: a standing order -------------------------------------------------------------------
AVOID = sdc("avoid", None, "the visitor")
STANDER = np.repeat([[0.0, 3.0]], 30, axis=0)  # stands 3 m north of the robot's start


def test_avoid_then_go_does_not_wait_for_the_avoid():
    robot = path((11, 0, 11))  # straight to the kitchen, 3 m from the stander at the closest
    verdict = run(robot, {"visitor": STANDER}, AVOID, sdc("go", "to", "the kitchen"))
    assert verdict.ok, verdict.summary
    assert verdict.clauses[1].start_step == 0  # the go starts with the avoid


def test_go_while_avoiding_holds_the_avoid_over_the_go():
    # the stander is 2 m north of the route at x=5: the robot passes within 2 m
    near = np.repeat([[5.0, 2.0]], 30, axis=0)
    robot = path((11, 0, 11))
    for order in (
        (AVOID, sdc("go", "to", "the kitchen")),
        (sdc("go", "to", "the kitchen"), AVOID),
    ):
        verdict = run(robot, {"visitor": near}, *order)
        avoid = next(c for c in verdict.clauses if c.verb == "avoid")
        assert avoid.ok is False and avoid.start_step == 0, verdict.summary
        # the robot is at x=3.5 (1.5 m short of x=5, 2.5 m from the stander) at step 7:
        # the first step strictly closer than 2.5 m is step 8 (x=4, 2.24 m)
        assert avoid.failed_step == 8


# -- meet and bring ----------------------------------------------------------------------------
def test_meet_stops_short_of_the_person():
    person = np.repeat([[10.0, 0.0]], 25, axis=0)
    verdict = run(path((9, 0, 9)), {"visitor": person}, sdc("meet", None, "the visitor"))
    assert verdict.ok, verdict.summary
    through = run(path((10, 0, 10)), {"visitor": person}, sdc("meet", None, "the visitor"))
    assert through.ok is False and "touched visitor" in through.summary


# -- wait --------------------------------------------------------------------------------------
WALKER = path((-10, 0, 10), start=(-20, 0))  # walks from x=-20 to x=-10 in 10 s


def test_wait_for_the_person_stays_put_until_they_come():
    robot = np.repeat([[-8.0, 0.0]], 21, axis=0)  # stays at x=-8: the walker comes within 2 m
    verdict = run(robot, {"visitor": WALKER}, sdc("wait", "for", "the visitor"))
    assert verdict.ok, verdict.summary
    # one who walks off to meet them (3 m towards them) did not wait
    walks = path((-11, 1, 3), start=(-8, 1))  # 1 m to the side of the walker's line
    verdict = run(walks, {"visitor": WALKER}, sdc("wait", "for", "the visitor"))
    assert verdict.ok is False and "moved 3.0 m before the person came" in verdict.summary


def test_wait_for_the_person_in_a_place():
    # the lounge is [-12,-10]: the robot drives in and waits at x=-10.5
    robot = np.vstack([path((-10.5, 0, 5), start=(-5, 0)), np.repeat([[-10.5, 0]], 10, axis=0)])
    walker = path((-12.0, 0.0, 15), start=(-27.0, 0.0))  # 1 m/s, 2 m from the robot at t=14.5
    split = (sdc("wait", "for", "the visitor"), sdc(None, "in", "the lounge"))
    verdict = run(robot, {"visitor": walker}, *split)
    assert verdict.ok, verdict.summary
    # stepped out of the lounge (to x=-8 at t=7 s) and back in (t=9 s) before they came
    leaves = np.vstack(
        [
            path((-10.5, 0, 5), start=(-5, 0)),
            path((-8, 0, 2), (-10.5, 0, 2), start=(-10.5, 0))[1:],
            np.repeat([[-10.5, 0]], 14, axis=0),
        ]
    )
    verdict = run(leaves, {"visitor": walker}, *split)
    assert verdict.ok is False and "left 'lounge' before the person came" in verdict.summary


def test_wait_at_a_place_stays_inside():
    robot = pad(path((11, 0, 11)), 30)  # into the kitchen and stays
    assert run(robot, {}, sdc("wait", "at", "the kitchen")).ok
    out_again = np.vstack([path((11, 0, 11)), path((14, 0, 3), start=(11, 0))])
    verdict = run(out_again, {}, sdc("wait", "at", "the kitchen"))
    assert verdict.ok is False and "left 'kitchen' after reaching it" in verdict.summary


# -- stop and come back ------------------------------------------------------------------------
def test_stop_halts_soon_after_the_clause_start_and_stays_put():
    go_then_stop = (sdc("go", "to", "the kitchen"), sdc("stop", None, None))
    # enters the kitchen at x=10 (step 20), rolls on to x=11 (step 22), stays: halted
    stays = pad(path((11, 0, 11)), 30)
    assert run(stays, {}, *go_then_stop).ok
    # rolls on, then drifts 1.5 m north over 3 s (steps 23..28): 2 s after the stop clause
    # began (step 24, y=0.5) it is still moving, 1.0 m more by the end
    drifts = np.vstack([path((11, 0, 11)), path((11, 1.5, 3), start=(11, 0))[1:]])
    verdict = run(drifts, {}, *go_then_stop)
    assert verdict.ok is False and verdict.clauses[1].start_step == 20
    # y = 0.25 m per step from step 23; at step 24 (2 s in) y=0.5; y=1.0 (step 26) is exactly
    # 0.5 m on, y=1.25 (step 27) the first more than 0.5 m
    assert verdict.clauses[1].failed_step == 27
    strict = Thresholds(stop_grace=0.0)  # a scenario may ask for a dead stop
    assert not run(stays, {}, *go_then_stop, thresholds=strict).ok


def test_come_back_ends_near_the_start_or_the_speaker():
    out_and_back = np.vstack([path((11, 0, 11)), path((1, 0, 10), start=(11, 0))])
    go_back = (sdc("go", "to", "the kitchen"), sdc("come", "back", None))
    assert run(out_and_back, {}, *go_back).ok  # ends 1 m from its start
    assert run(out_and_back, {}, sdc("go", "to", "the kitchen"), sdc("return", None, None)).ok
    stays = pad(path((11, 0, 11)), 50)
    verdict = run(stays, {}, *go_back)
    assert verdict.ok is False and "ended 11.0 m from where it started" in verdict.summary
    # with a speaker, back means back to them: ann waits at x=5
    ann = np.repeat([[5.0, 1.0]], len(out_and_back), axis=0)
    verdict = run(out_and_back, {"ann": ann}, *go_back, speaker="ann")
    assert verdict.ok is False and "from the speaker" in verdict.summary


# -- the registry: a verb with no rule, and a user's rule --------------------------------------
def test_a_verb_with_no_rule_is_not_judged_never_obeyed_or_not():
    verdict = run(path((11, 0, 11)), {}, sdc("retreat", "from", "the kitchen"))
    assert verdict.ok is None and verdict.status == "not judged"
    assert verdict.summary.startswith("not judged: clause 1 retreat")
    # a failing clause beside it still makes the run not obeyed
    verdict = run(path((1, 0, 1)), {}, sdc("go", "to", "the lounge"), sdc("retreat", None, None))
    assert verdict.ok is False


def test_a_users_retreat_rule_is_judged_once_declared():
    @judge_rule("retreat", person=True)
    def retreat(clause):
        gap = clause.distance()
        return Check(gap >= gap[0] + 3.0, lambda j: f"{gap[0]:.1f} m -> {gap[j]:.1f} m")

    try:
        person = np.repeat([[2.0, 0.0]], 11, axis=0)
        away = path((-5, 0, 5))  # 2 m -> 7 m from the visitor
        assert run(away, {"visitor": person}, sdc("retreat", "from", "the visitor")).ok
        verdict = run(path((-2, 0, 5)), {"visitor": person}, sdc("retreat", None, "him"))
        assert verdict.ok is False and "2.0 m -> 4.0 m" in verdict.summary
        with pytest.raises(JudgeRuleError, match="exists"):
            judge_rule("retreat")(retreat)
    finally:
        unregister_rule("retreat")
    assert lookup_rule("retreat") is None


def test_a_user_rule_that_raises_fails_its_clause_with_a_reason():
    @judge_rule("explode")
    def explode(clause):
        raise RuntimeError("boom")

    try:
        verdict = run(path((1, 0, 1)), {}, sdc("explode", None, None))
        assert verdict.ok is False and "raised RuntimeError: boom" in verdict.summary
    finally:
        unregister_rule("explode")
