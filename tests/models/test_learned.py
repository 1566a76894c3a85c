"""Learned families: probabilities move with meaning on hand-made paths, and they load,
register and switch through the registry."""

import numpy as np
import pytest

from factorgraph_nl.models import learned
from factorgraph_nl.models.classifiers import classifier_from_dict
from factorgraph_nl.models.registry import lookup
from factorgraph_nl.world import load_world
from factorgraph_nl.world.entities import Region

DT = 1.0


@pytest.fixture(scope="module")
def willow():
    return load_world("willow")


@pytest.fixture(autouse=True)
def shipped():
    learned.use_models("shipped")
    yield
    learned.use_models("shipped")


def _line(a, b, seconds, dt=DT):
    t = np.linspace(0.0, 1.0, int(seconds / dt) + 1)[:, None]
    return np.asarray(a, float) + t * (np.asarray(b, float) - np.asarray(a, float))


def _region(willow, name):
    place = willow.places.place(name)
    return Region(place.polygon, place.centroid, place.center, place.radius)


def _path_to(willow, start, place):
    goal = willow.roadmap.free_point_in(willow.places.place(place))
    route = willow.roadmap.route(start, goal)
    from factorgraph_nl.world.paths import whole_pieces

    return whole_pieces(route[None], 16)[0]


def test_to_the_kitchen_prefers_a_path_ending_in_the_kitchen(willow):
    to = lookup("relation", "to")
    kitchen = _region(willow, "kitchen")
    start = willow.roadmap.free_point_in(willow.places.place("lounge"))
    paths = np.stack([_path_to(willow, start, "kitchen"), _path_to(willow, start, "lobby")])
    scores = to(paths, kitchen)
    assert scores[0] > scores[1] + 2.0  # e^2: many times more "to the kitchen"
    assert np.exp(scores[0]) > 0.5


def _walker(seconds=30, speed=0.8, dt=DT):
    return _line([10.0, 20.0], [10.0 + speed * seconds, 20.0], seconds, dt)


def test_following_behind_is_more_follow_than_walking_away():
    follow = lookup("verb", "follow")
    person = _walker()
    behind = person - [1.5, 0.0]
    away = _line(person[0] - [1.5, 0], person[0] - [1.5 + 24.0, 0], 30)
    scores = follow(np.stack([behind, away]), np.stack([person, person]), dt=DT)
    assert scores[0] > scores[1] + 1.0 and np.exp(scores[0]) > 0.9


def test_bringing_the_person_is_more_bring_than_going_alone():
    bring = lookup("verb", "bring")
    person_at, destination = np.array([15.0, 20.0]), np.array([35.0, 20.0])
    robot_to_person = _line([5.0, 20.0], person_at - [1.0, 0], 12)
    together = _line(person_at - [1.0, 0], destination, 25)[1:]
    robot = np.concatenate([robot_to_person, np.repeat(robot_to_person[-1:], 2, 0), together])
    person = np.concatenate(
        [np.repeat(person_at[None], len(robot_to_person) + 3, 0), together[1:] - [1.2, 0]]
    )
    person = np.concatenate([person, np.repeat(person[-1:], len(robot) - len(person), 0)])
    alone = _line([5.0, 20.0], destination, len(robot) - 1)
    still_person = np.repeat(person_at[None], len(robot), 0)
    scores = bring(np.stack([robot, alone]), np.stack([person, still_person]), dt=DT)
    assert scores[0] > scores[1] + 2.0


def test_meet_and_avoid_move_with_their_meaning():
    meet, avoid = lookup("verb", "meet"), lookup("verb", "avoid")
    person = np.repeat(np.array([[20.0, 20.0]]), 21, 0)
    approach = _line([8.0, 20.0], [19.0, 20.0], 20)
    stay_far = np.repeat(np.array([[8.0, 20.0]]), 21, 0)
    m = meet(np.stack([approach, stay_far]), np.stack([person, person]), dt=DT)
    assert m[0] > m[1] + 2.0
    coming = _line([20.0, 20.0], [9.0, 20.0], 20)
    dodge = _line([8.0, 20.0], [8.0, 32.0], 20)
    wait = np.repeat(np.array([[8.0, 20.0]]), 21, 0)
    a = avoid(np.stack([dodge, wait]), np.stack([coming, coming]), dt=DT)
    assert a[0] > a[1] + 2.0


def test_time_step_is_resampled():
    follow = lookup("verb", "follow")
    person = _walker(dt=0.1)
    behind = person - [1.5, 0.0]
    fine = follow(behind[None], person[None], dt=0.1)
    coarse = follow(behind[None, ::10], person[None, ::10], dt=1.0)
    np.testing.assert_allclose(fine, coarse, atol=1e-9)  # same states at the 1 s grid


def test_family_equals_its_classifier_on_the_features():
    from factorgraph_nl.models.features import verb_features
    from factorgraph_nl.models.training import VERB_CONFIG

    person = _walker()
    figure = person - [1.5, 0.0]
    entry = learned.load_models("verb")["payload"]["models"]["follow"]
    model = classifier_from_dict(entry[entry["shipped"]])
    expected = model.predict_log_proba(
        verb_features(figure[None], person[None], dt=DT, config=VERB_CONFIG)
    )[:, 1]
    np.testing.assert_allclose(
        lookup("verb", "follow")(figure[None], person[None], dt=DT), expected
    )


def test_missing_landmark_is_uninformative_except_for_go():
    figure = _walker()[None]
    assert lookup("verb", "follow")(figure, None, dt=DT).tolist() == [0.0]
    moving, still = lookup("verb", "go")(
        np.stack([figure[0], np.repeat(figure[:, :1], 31, 1)[0]]), None, dt=DT
    )
    assert moving > still


def test_variants_switch_the_registry():
    assert lookup("relation", "at").function.__name__ == "learned_in"  # aliases follow
    learned.use_models("geometric")
    assert lookup("verb", "follow").function.__module__ == "factorgraph_nl.models.verbs.follow"
    assert lookup("relation", "at").function.__module__ == "factorgraph_nl.models.relations.goal"
    learned.use_models("naive_bayes")
    assert learned.current_variant() == "naive_bayes"
    person = _walker()
    nb = lookup("verb", "follow")(person[None] - [1.5, 0], person[None], dt=DT)
    learned.use_models("logistic")
    lr = lookup("verb", "follow")(person[None] - [1.5, 0], person[None], dt=DT)
    assert nb[0] != lr[0]
    with pytest.raises(Exception, match="unknown model variant"):
        learned.use_models("forest")


def test_every_verb_and_relation_is_learned():
    for name in learned.VERBS:
        assert lookup("verb", name).function.__name__.startswith("learned_")
    for name in learned.RELATIONS:
        assert lookup("relation", name).function.__name__.startswith("learned_")


def test_standing_still_is_only_in_or_near():
    # The planner always offers "stay": a still figure is "in" a room it is in (and "to" it:
    # the judge's "to" is ending inside, so a robot already there has obeyed) and "near" one
    # it stands next to, and no motion relation at all.
    room = Region(np.array([[0.0, 0], [4, 0], [4, 4], [0, 4]]))
    inside, beside = np.full((1, 16, 2), 2.0), np.tile([[5.0, 2.0]], (1, 16, 1))
    assert np.exp(lookup("relation", "in")(inside, room)[0]) > 0.9
    assert np.exp(lookup("relation", "to")(inside, room)[0]) > 0.9
    assert np.exp(lookup("relation", "near")(beside, room)[0]) > 0.9
    assert np.exp(lookup("relation", "to")(beside, room)[0]) < 0.1
    for name in ("through", "past", "across", "along", "around", "away from", "down"):
        for still in (inside, beside):
            assert np.exp(lookup("relation", name)(still, room)[0]) < 0.1, name


def test_avoid_tells_a_2_m_pass_from_a_3_5_m_pass():
    # The band the demonstrations never taught (1.8-2.7 m): a person walks at 0.8 m/s
    # towards the robot's corridor and the robot drives past them at 1.2 m/s.
    avoid = lookup("verb", "avoid")
    person = _line([30.0, 20.0], [6.0, 20.0], 30)
    near, clear = (_line([0.0, 20.0 + d], [36.0, 20.0 + d], 30) for d in (2.0, 3.5))
    scores = avoid(np.stack([near, clear]), np.stack([person, person]), dt=DT)
    assert scores[1] > scores[0] + 2.0 and np.exp(scores[1]) > 0.5


def test_bring_is_not_driving_off_alone_at_top_speed():
    # Planner-like: constant 1.2 m/s, the person left standing 6 m from the start.
    bring = lookup("verb", "bring")
    person = np.repeat(np.array([[16.0, 20.0]]), 31, 0)
    alone = _line([10.0, 20.0], [10.0, 56.0], 30)
    reach = np.concatenate([_line([10.0, 20.0], [15.0, 20.0], 5), np.repeat([[15.0, 20.0]], 25, 0)])
    scores = bring(np.stack([reach, alone]), np.stack([person, person]), dt=DT)
    assert scores[0] > scores[1] + 2.0 and scores[1] < -2.0


def test_go_is_a_going_whatever_the_landmark():
    # The relation says where ("to", "away from", "past"); go's model scores the figure
    # against its own end, so the landmark given does not matter and staying is not going.
    go = lookup("verb", "go")
    moving = _line([0.0, 0.0], [20.0, 0.0], 20)
    still = np.repeat(np.array([[0.0, 0.0]]), 21, 0)
    place_behind = np.repeat(np.array([[-15.0, 0.0]]), 21, 0)
    scores = go(np.stack([moving, still]), np.stack([place_behind, place_behind]), dt=DT)
    np.testing.assert_allclose(scores, go(np.stack([moving, still]), None, dt=DT))
    assert scores[0] > scores[1] + 2.0 and np.exp(scores[0]) > 0.5
