"""The judge's go rules (docs/judge.md and the documented extra relations), on hand-made tracks.

Layout (see _sim_helpers.world_places): kitchen [10,12]x[-1,1], lounge [-12,-10]x[-1,1],
hall [0,20]x[9,11], column disc (10,3) r=1. Expected outcomes are worked out by hand from
the rule texts.
"""

from __future__ import annotations

import numpy as np
import pytest
from _sim_helpers import DT, path, sdc, world_places

from factorgraph_nl.sim.judge import Motion, Thresholds, judge

PLACES = world_places()


def run(robot: np.ndarray, *sdcs: dict, people: dict | None = None, **kw):
    motion = Motion(np.arange(len(robot)) * DT, robot, people or {})
    return judge(motion, list(sdcs), PLACES, **kw)


@pytest.mark.parametrize("relation", ["to", "into", "in", "at", None])
def test_go_to_passes_when_the_robot_ends_inside(relation: str | None) -> None:
    verdict = run(path((11, 0, 11)), sdc("go", relation, "the kitchen"))
    assert verdict.ok, verdict.summary
    # first step inside x >= 10: the robot moves 0.5 m per step -> step 20 (x = 10.0)
    assert verdict.clauses[0].satisfied_step == 20


@pytest.mark.parametrize("relation", ["to", "into", "at"])
def test_go_to_fails_short_of_the_place(relation: str) -> None:
    verdict = run(path((8, 0, 8)), sdc("go", relation, "the kitchen"))
    assert not verdict.ok
    assert "2.0 m outside 'kitchen'" in verdict.clauses[0].reason
    assert verdict.summary.startswith("not obeyed: clause 1 go")


def test_go_to_fails_when_it_passes_through_and_leaves() -> None:
    assert not run(path((20, 0, 20)), sdc("go", "to", "the kitchen")).ok


def test_towards_halves_the_centre_distance() -> None:
    # start (-9, 0): 20 m from the centre (11, 0); need <= 10 m at the end
    start = (-9.0, 0.0)
    assert run(path((1, 0, 10), start=start), sdc("go", "towards", "the kitchen")).ok
    assert not run(path((0.5, 0, 10), start=start), sdc("go", "towards", "the kitchen")).ok
    assert run(path((11, 0, 10), start=start), sdc("move", "toward", "the kitchen")).ok


def test_away_from_needs_five_more_metres() -> None:
    # start x=8: 2 m from the kitchen; need >= 7 m: x <= 3
    start = (8.0, 0.0)
    assert run(path((3, 0, 5), start=start), sdc("go", "away from", "the kitchen")).ok
    assert not run(path((4, 0, 5), start=start), sdc("go", "away from", "the kitchen")).ok


def test_past_comes_close_and_ends_beyond() -> None:
    # column at (10, 3), r = 1: the line y = 0 passes 2 m from it
    assert run(path((20, 0, 20)), sdc("go", "past", "the column")).ok
    # stops level with it: 2 m away, not beyond
    assert not run(path((10, 0, 10)), sdc("go", "past", "the column")).ok
    # passes far away (y = -10): never within 3 m
    far = path((20, -10, 20), start=(0.0, -10.0))
    assert "closest" in run(far, sdc("go", "past", "the column")).clauses[0].reason
    assert not run(far, sdc("go", "past", "the column")).ok


def test_through_enters_and_leaves() -> None:
    assert run(path((20, 0, 20)), sdc("go", "through", "the kitchen")).ok
    assert not run(path((11, 0, 11)), sdc("go", "through", "the kitchen")).ok  # ends inside
    assert not run(path((20, 5, 20), start=(0, 5)), sdc("go", "through", "the kitchen")).ok


def test_into_and_back_out_the_same_way_is_not_through() -> None:
    # the kitchen is 2 m wide: leaving it less than 1 m from where it came in is not across
    back_out = path((11, 0, 11), (0, 0.5, 11))
    verdict = run(back_out, sdc("go", "through", "the kitchen"))
    assert not verdict.ok
    assert "left it 0.1 m from where it came in (need >= 1.0 m" in verdict.clauses[0].reason


def test_out_of_starts_inside_ends_outside() -> None:
    assert run(path((20, 0, 9), start=(11, 0)), sdc("go", "out of", "the kitchen")).ok
    assert not run(path((20, 0, 20)), sdc("go", "out of", "the kitchen")).ok


@pytest.mark.parametrize("relation", ["near", "by", "next to"])
def test_near_ends_within_two_metres(relation: str) -> None:
    assert run(path((13.5, 0, 14)), sdc("go", relation, "the kitchen")).ok  # 1.5 m
    assert not run(path((14.5, 0, 14)), sdc("go", relation, "the kitchen")).ok  # 2.5 m


def test_down_the_hall_needs_five_metres_along_it() -> None:
    assert run(path((12, 10, 10), start=(2, 10)), sdc("go", "down", "the hall")).ok
    # crossing the 2 m wide hall: 2 m inside + 2 x 0.5 m band = 3 m < 5 m
    crossing = path((5, 15, 10), start=(5, 5))
    assert not run(crossing, sdc("go", "along", "the hall")).ok


def test_across_ends_on_the_other_side() -> None:
    assert run(path((5, 15, 10), start=(5, 5)), sdc("go", "across", "the hall")).ok
    back = path((5, 10, 5), (5, 5, 5), start=(5, 5))
    assert not run(back, sdc("go", "across", "the hall")).ok


def test_around_turns_half_way_round() -> None:
    angles = np.linspace(np.pi, 0, 41)  # over the top of the column, radius 3
    arc = np.stack([10 + 3 * np.cos(angles), 3 + 3 * np.sin(angles)], axis=1)
    assert run(arc, sdc("go", "around", "the column")).ok
    assert not run(arc[:15], sdc("go", "around", "the column")).ok  # 70 degrees only


def test_bare_go_needs_some_motion() -> None:
    assert run(path((2, 0, 2)), sdc("go")).ok
    assert not run(path((0, 0, 2)), sdc("go")).ok


def test_go_to_a_person_ends_within_person_radius() -> None:
    person = np.repeat([[10.0, 0.0]], 21, axis=0)
    assert run(path((9, 0, 10)), sdc("go", "to", "the person"), people={"bob": person}).ok
    assert not run(path((8, 0, 10)), sdc("go", "to", "the person"), people={"bob": person}).ok


def test_unknown_relation_and_landmark_fail_with_reasons() -> None:
    verdict = run(path((11, 0, 11)), sdc("go", "behind", "the kitchen"))
    assert not verdict.ok and "unknown relation 'behind'" in verdict.clauses[0].reason
    verdict = run(path((11, 0, 11)), sdc("go", "to", "the bakery"))
    assert not verdict.ok and "'the bakery'" in verdict.clauses[0].reason


def test_a_verb_with_no_judge_rule_is_not_judged() -> None:
    verdict = run(path((11, 0, 11)), sdc("dance", "to", "the kitchen"))
    assert verdict.ok is None and verdict.status == "not judged"
    assert verdict.clauses[0].ok is None and "no judge rule for verb 'dance'" in verdict.summary


def test_synonym_verbs_are_go() -> None:
    for verb in ("walk", "head", "move", "drive"):
        assert run(path((11, 0, 11)), sdc(verb, "to", "the kitchen")).ok, verb


def test_thresholds_can_be_overridden() -> None:
    ends = path((14.5, 0, 14))  # 2.5 m from the kitchen
    assert not run(ends, sdc("go", "near", "the kitchen")).ok
    assert run(ends, sdc("go", "near", "the kitchen"), thresholds=Thresholds(near_distance=3)).ok


def test_object_landmarks_resolve_to_their_place_or_a_disc() -> None:
    from factorgraph_nl.sim.trace import Grounding

    fridge = [Grounding(0, "object", "refrigerator 1")]
    # the fridge is inside the kitchen: "to the fridge" means ending in the kitchen
    assert run(path((10.2, 0, 11)), sdc("go", "to", "the fridge"), groundings=fridge).ok
    plant = [Grounding(0, "object", "plant 1")]  # in no place: 1.5 m disc at (-5, 5)
    assert run(path((-5, 4, 5)), sdc("go", "to", "the plant"), groundings=plant).ok
    assert not run(path((-5, 3, 5)), sdc("go", "to", "the plant"), groundings=plant).ok
    # no grounding: the object class is looked up from the text
    assert run(path((-5, 4, 5)), sdc("go", "to", "the plant")).ok


def test_place_grounding_wins_over_the_text() -> None:
    from factorgraph_nl.sim.trace import Grounding

    grounding = [Grounding(0, "place", "kitchen")]
    assert run(path((11, 0, 11)), sdc("go", "to", "the break room"), groundings=grounding).ok


@pytest.mark.parametrize("lemma", ["go", "leave", "exit", "get"])
def test_leaving_a_place_is_judged_as_go_out_of(lemma: str) -> None:
    # start in the kitchen (11, 0), drive out west to x = 8; then back in and stay
    left = run(path((8, 0, 6), start=(11.0, 0.0)), sdc(lemma, "out of", "the kitchen"))
    assert left.ok, left.summary
    assert left.clauses[0].verb == "go"
    stayed = run(path((11.5, 0, 6), start=(11.0, 0.0)), sdc(lemma, "out of", "the kitchen"))
    assert not stayed.ok and "ends inside" in stayed.clauses[0].reason


def test_get_with_a_person_is_still_bring() -> None:
    from factorgraph_nl.sim.judge import normalise_verb

    assert normalise_verb("get", person_object=True, relation="to") == "bring"
    assert normalise_verb("get", relation="out of") == "go"
