"""Built-in verb, relation, landmark, figure and prior families on hand-made arrays.

Expected values come from the documented formulas (log sigmoid thresholds) by hand.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from factorgraph_nl.models.landmarks import (
    EXACT,
    GENERIC,
    HEAD,
    UNMATCHED,
    normalise,
    object_landmark,
    person_landmark,
    place_landmark,
)
from factorgraph_nl.models.paramfile import params_dir
from factorgraph_nl.models.prior import (
    REVERSAL_COST,
    person_path_log_prior,
    reversal_count,
    robot_path_log_prior,
)
from factorgraph_nl.models.registry import builtin_families, lookup
from factorgraph_nl.world.entities import Entity, Region


@pytest.fixture(scope="module", autouse=True)
def _geometric_families():
    # Learned models may have replaced the built-in names; these tests pin the geometric ones.
    with builtin_families():
        yield


def log_sigmoid(x: float) -> float:
    return -math.log1p(math.exp(-x))


def line(xs, y=0.0) -> np.ndarray:
    return np.array([[x, y] for x in xs], dtype=float)


# ------------------------------------------------------------------ verbs
def test_go_scores_the_planned_displacement() -> None:
    go = lookup("verb", "go")
    figure = np.stack([line([0, 0, 2]), line([0, 0, 0])])
    got = go(figure, None, history_steps=2, dt=1.0)
    # 2 m moved: log sigmoid((2 - 1) / 0.5); 0 m: log sigmoid(-2)
    assert got == pytest.approx([log_sigmoid(2.0), log_sigmoid(-2.0)])


def test_follow_prefers_staying_a_little_behind() -> None:
    follow = lookup("verb", "follow")
    person = line([3, 4, 5, 6, 7])
    behind = person - [1.5, 0]
    far = person - [10.0, 0]
    touching = person.copy()
    scores = follow(np.stack([behind, far, touching]), np.stack([person] * 3), history_steps=1)
    assert scores[0] > scores[2] and scores[0] > scores[1]
    # behind: d = 1.5 everywhere; Hall's social zone 3.6 m, close personal phase 0.75 m,
    # close social phase 2.1 m (world/personal_space.py)
    expected = log_sigmoid(2.1 / 0.5) + log_sigmoid(0.75 / 0.2) + log_sigmoid(0.6 / 0.5)
    assert scores[0] == pytest.approx(expected)


def test_meet_needs_apart_then_together() -> None:
    meet = lookup("verb", "meet")
    person = line([0, 0, 0])
    approach = line([6, 3, 1])
    together_all_along = line([0.5, 0.5, 0.5])
    scores = meet(np.stack([approach, together_all_along]), np.stack([person, person]))
    # start (6 - 2.1) / 0.5; end 2 x (1.2 - 1) / 0.5; 0.1 x the mean closeness over d = 6, 3, 1
    sooner = (log_sigmoid(-9.6) + log_sigmoid(-3.6) + log_sigmoid(0.4)) / 3
    assert scores[0] == pytest.approx(log_sigmoid(7.8) + 2 * log_sigmoid(0.4) + 0.1 * sooner)
    assert scores[0] > scores[1]


def test_meet_ends_no_better_closer_than_together_and_prefers_sooner() -> None:
    meet = lookup("verb", "meet")
    person = line([0, 0, 0, 0])
    at_arms_length = line([6, 3, 0.75, 0.75])
    bumping = line([6, 3, 0.75, 0.2])
    late = line([6, 6, 6, 0.75])
    scores = meet(np.stack([at_arms_length, bumping, late]), np.stack([person] * 3))
    # Ending at 0.2 m rather than 0.75 m is no better: the end term stops at 0.75 m (the
    # close personal phase), and the mean closeness differs by 0.1 x (ls(2) - ls(0.9)) / 4.
    difference = 0.1 * (log_sigmoid(2.0) - log_sigmoid(0.9)) / 4
    assert scores[1] - scores[0] == pytest.approx(difference)
    # Staying at 6 m for steps 1 and 2 instead of closing in to 3 m and 0.75 m costs more.
    later = (log_sigmoid(-3.6) - log_sigmoid(-9.6)) + (log_sigmoid(0.9) - log_sigmoid(-9.6))
    assert scores[0] - scores[2] == pytest.approx(0.1 * later / 4)


def test_avoid_keeps_the_distance() -> None:
    avoid = lookup("verb", "avoid")
    person = line([0, 1, 2, 3])
    clear = person + np.array([0, 5.0])
    close = person + np.array([0, 1.0])
    scores = avoid(np.stack([clear, close]), np.stack([person, person]), history_steps=1)
    # 5 m clear of someone whose social zone ends at 3.6 m
    assert scores[0] == pytest.approx(log_sigmoid(1.4 / 0.3) + log_sigmoid(1.4 / 0.5))
    assert scores[1] < -4


def test_avoid_sees_a_head_on_pass_between_states() -> None:
    # Robot and walker close at 2 m/s and pass 1 m apart half-way through a step: at the
    # states they are 2.2 m and more apart, but they did come within 1 m.
    avoid = lookup("verb", "avoid")
    walker = line([-1.0, 0.0, 1.0])
    passing = line([2.0, 0.0, -2.0], y=1.0)[[0, 2, 2]]  # 4 m in the first step, then stays
    wide = passing + np.array([0, 4.0])  # the same pass 5 m to the side
    assert np.linalg.norm(passing - walker, axis=1).min() > 2.2
    scores = avoid(np.stack([passing, wide]), np.stack([walker, walker]), history_steps=1)
    states_only = np.linalg.norm(passing - walker, axis=1)
    at_states = log_sigmoid((states_only.min() - 3.6) / 0.3)
    passing_at_1m = log_sigmoid((1.0 - 3.6) / 0.3)
    assert scores[0] < at_states - 3  # charged at the pass, not at the states
    assert scores[0] == pytest.approx(
        passing_at_1m + np.mean([log_sigmoid((d - 3.6) / 0.5) for d in states_only])
    )
    assert scores[1] > -1.0  # 5 m at the pass: clear


def test_bring_collects_then_stays_close() -> None:
    bring = lookup("verb", "bring")
    person = line([0, 0, 1, 2])
    collect = line([5, 1, 2, 3])
    leave = line([5, 1, 6, 9])
    scores = bring(np.stack([collect, leave]), np.stack([person, person]))
    assert scores[0] > scores[1] + 1


def test_person_verbs_without_a_landmark_are_uninformative() -> None:
    figure = np.zeros((2, 3, 2))
    for name in ("follow", "meet", "avoid", "bring"):
        assert lookup("verb", name)(figure, None, history_steps=1).tolist() == [0.0, 0.0]


# ------------------------------------------------------------------ relations
ROOM = Region(np.array([[10.0, -2], [14, -2], [14, 2], [10, 2]]))


def score(name: str, *paths: np.ndarray) -> np.ndarray:
    return lookup("relation", name)(np.stack(paths), ROOM)


def resampled(points, k=16) -> np.ndarray:
    points = np.asarray(points, dtype=float)
    s = np.linspace(0, 1, k)
    t = np.linspace(0, 1, len(points))
    return np.stack([np.interp(s, t, points[:, 0]), np.interp(s, t, points[:, 1])], axis=-1)


INTO = resampled([[0, 0], [12, 0]])
SHORT = resampled([[0, 0], [4, 0]])
THROUGH = resampled([[0, 0], [20, 0]])
AWAY = resampled([[11, 0], [-5, 0]])
OUT = resampled([[12, 0], [20, 0]])
SIDE = resampled([[0, 3.0], [20, 3.0]])


@pytest.mark.parametrize(
    ("relation", "good", "bad"),
    [
        ("to", INTO, SHORT),
        ("into", INTO, OUT),
        ("in", INTO, SHORT),
        ("at", INTO, THROUGH),
        ("towards", resampled([[0, 0], [8, 0]]), AWAY),
        ("near", INTO, AWAY),
        ("from", OUT, INTO),
        ("away from", AWAY, INTO),
        ("out of", OUT, INTO),
        ("past", SIDE, INTO),
        ("through", THROUGH, INTO),
        ("by", SIDE, SHORT),
        ("across", THROUGH, SIDE),
        ("down", resampled([[10.5, 0], [13.5, 0]]), SIDE),
    ],
)
def test_relation_prefers_the_matching_path(relation, good, bad) -> None:
    scores = score(relation, good, bad)
    assert scores[0] > -1.0 > scores[1], (relation, scores)


def test_to_formula() -> None:
    # the end of SHORT is 6 m outside the room (depth -6 m): log sigmoid((-6 - 0.25) / 0.15)
    assert score("to", SHORT)[0] == pytest.approx(log_sigmoid((-6.0 - 0.25) / 0.15))


def test_around_needs_half_a_turn() -> None:
    angle = np.linspace(0, 1.2 * np.pi, 16)
    arc = np.stack([12 + 4 * np.cos(angle), 4 * np.sin(angle)], axis=-1)
    scores = score("around", arc, SIDE)
    assert scores[0] > -1.0 > scores[1]


# ------------------------------------------------------------------ landmarks
def test_normalise_folds_determiners_plurals_and_synonyms() -> None:
    assert normalise("The Bathroom") == "restroom"
    assert normalise("the elevators") == "elevator"
    assert normalise("a kitchenette") == "kitchen"
    assert normalise("the men's restroom") == "men restroom"


def test_place_matches() -> None:
    places = [
        Entity("kitchen", "place", "kitchen", ("break room",)),
        Entity("men's restroom", "place", "men's restroom"),
        Entity("32-331", "place", "32-331", contents=("refrigerator",)),
        Entity("copy room", "place", "copy room"),
    ]
    kitchen = place_landmark("the kitchen", places).tolist()
    # P(kitchen | refrigerator) from the shipped table, read independently of the family
    table = json.loads((params_dir() / "object_rooms.json").read_text())["payload"]
    fridge = table["rooms_given_object"]["refrigerator"]["kitchen"]
    assert kitchen[0] == EXACT and kitchen[1] == UNMATCHED and kitchen[3] == UNMATCHED
    assert kitchen[2] == pytest.approx(math.log(0.9 * fridge))
    assert place_landmark("the break room", places)[0] == EXACT
    assert place_landmark("the bathroom", places).tolist()[1] == HEAD
    assert place_landmark("the copy area", places).tolist()[3] == math.log(0.3)
    assert place_landmark("the moon", places).tolist() == [UNMATCHED] * 4


def test_object_matches_class_and_synonym() -> None:
    fridge = Entity("refrigerator 1", "object", "refrigerator 1", class_name="refrigerator")
    couch = Entity("couch 1", "object", "couch 1", class_name="couch")
    assert object_landmark("the fridge", [fridge, couch]).tolist() == [EXACT, UNMATCHED]
    assert object_landmark("the sofas", [fridge, couch]).tolist() == [UNMATCHED, EXACT]


def test_person_matches() -> None:
    people = [
        Entity("bob", "person", "bob", ("visitor",)),
        Entity("ann", "person", "ann", speaker=True),
    ]
    assert person_landmark("Bob", people).tolist() == [EXACT, UNMATCHED]
    assert person_landmark("the visitor", people).tolist() == [EXACT, UNMATCHED]
    assert person_landmark("me", people).tolist() == [UNMATCHED, EXACT]
    assert person_landmark("the person", people).tolist() == [GENERIC, GENERIC]
    assert person_landmark("him", people).tolist() == [GENERIC, GENERIC]


# ------------------------------------------------------------------ prior
def test_reversals_are_counted_and_charged() -> None:
    straight = line([0, 1, 2, 3, 4])
    u_turn = line([0, 1, 2, 1, 0])
    corner = np.array([[0, 0], [1, 0], [1, 1], [1, 2]], dtype=float)  # a 90 degree turn
    assert reversal_count(np.stack([straight, u_turn])).tolist() == [0, 1]
    assert reversal_count(corner[None]).tolist() == [0]
    prior = robot_path_log_prior(np.stack([straight, u_turn]), history_steps=1, dt=1.0, speed=1.2)
    assert prior.tolist() == [0.0, -REVERSAL_COST]


def test_an_out_and_back_between_two_states_costs_a_reversal() -> None:
    # 0.5 m down a dead end and back within one 1 s step: the states show a 1 s wait, the
    # pieces (out, back, on) the reversal. Without the pieces it would be free.
    states = np.array([[[0.0, 0.0], [0.0, 0.0], [0.0, 1.0], [0.0, 2.0]]])
    out = np.linspace([0.0, 0.0], [0.5, 0.0], 4)
    back, on = out[::-1], np.linspace([0.0, 0.0], [0.0, 2.0], 4)
    pathlets = np.array([[4, 4, 9]])
    pieces = np.stack([out, back, on, on])[None], np.ones((1, 4), dtype=bool), pathlets
    kwargs = {"history_steps": 1, "dt": 1.0, "speed": 1.2}
    assert robot_path_log_prior(states, **kwargs).tolist() == [0.0]
    assert robot_path_log_prior(states, pieces=pieces, **kwargs).tolist() == [-REVERSAL_COST]
    # a piece that does not exist (beyond the horizon) has no joint
    unreached = pieces[0], np.array([[True, False, False, True]]), pathlets
    assert robot_path_log_prior(states, pieces=unreached, **kwargs).tolist() == [0.0]
    # nor a turn where two different pathlets meet (a join, not a known turning point)
    other = pieces[0], pieces[1], np.array([[4, 5, 9]])
    assert robot_path_log_prior(states, pieces=other, **kwargs).tolist() == [0.0]


def test_a_reversal_the_states_and_pieces_both_see_counts_once() -> None:
    u_turn = line([0, 1, 2, 1, 0])
    out, back = line(np.linspace(0, 2, 5)), line(np.linspace(2, 0, 5))
    pieces = np.stack([out, back, u_turn])[None], np.ones((1, 3), dtype=bool), np.array([[2, 2]])
    prior = robot_path_log_prior(u_turn[None], history_steps=1, dt=1.0, speed=1.2, pieces=pieces)
    assert prior.tolist() == [-REVERSAL_COST]


def test_reversing_the_current_motion_costs() -> None:
    history_then_back = line([0, 1, 2, 1, 0])  # history 0,1,2 then back
    history_then_on = line([0, 1, 2, 3, 4])
    prior = robot_path_log_prior(
        np.stack([history_then_back, history_then_on]), history_steps=3, dt=1.0, speed=1.2
    )
    assert prior.tolist() == [-REVERSAL_COST, 0.0]


def test_occupied_space_is_impossible() -> None:
    def free(xy):
        return ~((xy[..., 0] > 1.4) & (xy[..., 0] < 1.6))  # a thin wall at x = 1.5

    paths = np.stack([line([0, 1.0, 1.2]), line([0, 1.0, 2.0])])
    prior = robot_path_log_prior(paths, history_steps=1, dt=1.0, speed=1.2, is_free=free)
    assert prior[0] == 0.0 and prior[1] == -np.inf


def test_person_prior_prefers_their_observed_velocity() -> None:
    seen = [0.0, 0.8, 1.6]
    keep = line([*seen, 2.4, 3.2])
    stop = line([*seen, 1.6, 1.6])
    turn_back = line([*seen, 0.8, 0.0])
    prior = person_path_log_prior(
        np.stack([keep, stop, turn_back]), history_steps=3, dt=1.0, speed=0.8
    )
    # stop: |0 - 0.8|^2 / (2 * 0.4^2) = 2; turning back: 1.6^2 / 0.32 = 8, plus a reversal
    assert prior.tolist() == pytest.approx([0.0, -2.0, -8.0 - REVERSAL_COST])


def test_a_still_persons_walk_out_and_round_costs_its_speed() -> None:
    # Standing at the origin for 2 s, then two 0.8 m steps turning by 120 degrees (no
    # reversal): the net velocity is only 0.4 m/s (0.4^2 / 0.32 = 0.5 nats) but the
    # walking speed is 0.8 m/s: 0.8^2 / (2 * 0.4^2) = 2 nats.
    still = np.zeros((3, 2))
    out = np.array([[0.8, 0.0], [0.4, 0.8 * np.sin(np.deg2rad(60.0))]])
    round_walk = np.concatenate([still, out])
    stay = np.zeros((5, 2))
    prior = person_path_log_prior(np.stack([stay, round_walk]), history_steps=3, dt=1.0, speed=0.8)
    assert prior.tolist() == pytest.approx([0.0, -2.0])


def test_a_walkers_turn_costs_its_velocity_change_only() -> None:
    # Walking east at 0.8 m/s, then north at 0.8 m/s: |(-0.8, 0.8)|^2 / 0.32 = 4 nats; the
    # speed is unchanged, so nothing more.
    seen = np.array([[0.0, 0.0], [0.8, 0.0], [1.6, 0.0]])
    north = np.concatenate([seen, [[1.6, 0.8], [1.6, 1.6]]])
    prior = person_path_log_prior(north[None], history_steps=3, dt=1.0, speed=0.8)
    assert prior.tolist() == pytest.approx([-4.0])


def test_person_overspeed_is_penalised() -> None:
    walk = line([0, 0.8, 1.6])
    run = line([0, 3.0, 6.0])
    prior = person_path_log_prior(np.stack([walk, run]), history_steps=1, dt=1.0, speed=0.8)
    # no history: both differ from the (zero) observed velocity; running also over-speeds
    assert prior[1] < prior[0] - 5


def test_wait_stays_put_and_expects_the_person() -> None:
    wait = lookup("verb", "wait")
    still = line([2, 2, 2])
    leave = line([2, 3.2, 4.4])
    person = line([8, 5, 3])
    alone = wait(np.stack([still, leave]), None, history_steps=1)
    # still: moved 0 -> log sigmoid(1 / 0.3); leave: moved 2.4 m -> log sigmoid(-1.4 / 0.3)
    assert alone == pytest.approx([log_sigmoid(1 / 0.3), log_sigmoid(-1.4 / 0.3)])
    with_person = wait(still[None], person[None], history_steps=1)
    assert with_person[0] == pytest.approx(log_sigmoid(1 / 0.3) + log_sigmoid((2 - 1) / 0.5))


def test_for_is_not_spatial() -> None:
    assert score("for", INTO, AWAY).tolist() == [0.0, 0.0]
