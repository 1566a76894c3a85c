"""Prediction by the building: walkers head for places, and turn where their way turns."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.candidates.building_prediction import STILL_SPEED, BuildingPredictor
from factorgraph_nl.graph.clearance import CONTACT_COST, clearance_costs
from factorgraph_nl.world import load_world
from factorgraph_nl.world.personal_space import CONTACT_DISTANCE, PersonalSpace


def _walk(route: np.ndarray, speed: float, dt: float) -> np.ndarray:
    """Points every ``dt`` s along a polyline at ``speed`` (the walker's true track)."""
    steps = np.linalg.norm(np.diff(route, axis=0), axis=1)
    along = np.concatenate([[0.0], np.cumsum(steps)])
    wanted = np.arange(0.0, along[-1], speed * dt)
    return np.column_stack([np.interp(wanted, along, route[:, i]) for i in range(2)])


@pytest.fixture(scope="module")
def willow():
    return load_world("willow")


def test_walkers_who_turn_are_predicted_better_than_straight_on(willow):
    # Walks between random pairs of places by the roadmap's own routes (not the
    # predictor's fields). Where the way turns within the next 3 s, the building's
    # prediction beats constant velocity; where it runs straight, it stays close.
    predictor = BuildingPredictor.for_world(willow)
    points = [willow.roadmap.free_point_in(place) for place in willow.places.places]
    rng = np.random.default_rng(7)
    turning, turning_straight_on, straight = [], [], []
    for _ in range(30):
        i, j = rng.choice(len(points), 2, replace=False)
        track = _walk(willow.roadmap.route(points[i], points[j]), 0.8, 1.0)
        for now in range(2, len(track) - 3):
            seen, truth = track[now - 2 : now + 1], track[now + 3]
            before, after = seen[-1] - seen[-2], track[now + 3] - track[now + 2]
            turns = before @ after < np.cos(np.radians(45)) * np.hypot(*before) * np.hypot(*after)
            guess = predictor.most_likely(seen, dt=1.0, steps=3)[-1]
            error = float(np.linalg.norm(guess - truth))
            if turns:
                turning.append(error)
                turning_straight_on.append(np.linalg.norm(seen[-1] + 3 * before - truth))
            else:
                straight.append(error)
    assert len(turning) > 100 and len(straight) > 300
    assert np.mean(turning) < 0.75 * np.mean(turning_straight_on)
    assert np.mean(straight) < 0.8


def test_a_walker_who_walked_towards_a_place_is_predicted_to_keep_going_there(willow):
    predictor = BuildingPredictor.for_world(willow)
    kitchen = willow.roadmap.free_point_in(willow.places.place("kitchen"))
    lounge = willow.roadmap.free_point_in(willow.places.place("lounge"))
    track = _walk(willow.roadmap.route(lounge, kitchen), 0.8, 1.0)
    middle = len(track) // 2
    weights = predictor.goal_weights(track[middle - 2 : middle + 1])
    assert (
        predictor.names[int(np.argmax(weights))] == "kitchen"
        or weights[predictor.names.index("kitchen")] >= 0.1
    )
    assert abs(weights.sum() - 1.0) < 1e-9


def test_branches_are_weighted_and_start_where_the_walker_is(willow):
    predictor = BuildingPredictor.for_world(willow)
    lobby = willow.roadmap.free_point_in(willow.places.place("lobby"))
    kitchen = willow.roadmap.free_point_in(willow.places.place("kitchen"))
    track = _walk(willow.roadmap.route(lobby, kitchen), 0.8, 1.0)[:4]
    prediction = predictor.predict(track, dt=1.0, steps=10)
    assert prediction.futures.shape[1:] == (11, 2)
    assert np.allclose(prediction.futures[:, 0], track[-1])
    assert abs(prediction.weights.sum() - 1.0) < 1e-9 and (prediction.weights > 0).all()
    # each branch walks at the track's speed until it arrives
    moved = np.linalg.norm(np.diff(prediction.futures, axis=1), axis=-1)
    assert (moved <= 0.8 * 1.0 + 0.05).all()
    assert willow.roadmap.is_free(prediction.best).all()


def test_someone_standing_stays_and_someone_off_the_floor_walks_on(willow):
    predictor = BuildingPredictor.for_world(willow)
    here = willow.roadmap.free_point_in(willow.places.place("kitchen"))
    slow = np.array([here, here + np.array([STILL_SPEED * 0.5, 0.0])])
    assert np.allclose(predictor.most_likely(slow, dt=1.0, steps=4), slow[-1])
    xmin, _, ymin, _ = willow.map.extent()
    outside = np.array([[xmin - 50.0, ymin - 50.0], [xmin - 49.0, ymin - 50.0]])
    future = predictor.most_likely(outside, dt=1.0, steps=2)
    assert np.allclose(future[-1], [xmin - 47.0, ymin - 50.0])


def test_the_clearance_skip_changes_no_cost():
    # People far from every candidate are skipped; the costs must equal the full sum.
    rng = np.random.default_rng(3)
    robot = np.cumsum(rng.normal(0.0, 0.6, (40, 12, 2)), axis=1)
    spaces = {
        f"p{k}": PersonalSpace(
            np.cumsum(rng.normal(0.0, 0.6, (12, 2)), axis=0) + rng.uniform(-8, 8, 2),
            1.2,
            weight=float(rng.uniform(0.1, 1.0)),
        )
        for k in range(30)
    }
    got = clearance_costs(robot, spaces, dt=1.0)
    want = np.zeros(len(robot))
    for space in spaces.values():
        # closest approach during each step, densely sampled
        t = np.linspace(0.0, 1.0, 201)[None, None, :, None]
        r = robot[:, :-1, None] + t * np.diff(robot, axis=1)[:, :, None]
        p = space.states[None, :-1, None] + t * np.diff(space.states, axis=0)[None, :, None]
        during = np.linalg.norm(r - p, axis=-1).min(axis=-1)
        now = np.linalg.norm(robot[:, 0] - space.states[0], axis=-1)
        limit = np.minimum(CONTACT_DISTANCE, now - 1e-6)[:, None]
        depth = (1.2 - np.clip(during, CONTACT_DISTANCE, 1.2)) / (1.2 - CONTACT_DISTANCE)
        cost = CONTACT_COST * (during < limit).sum(axis=1) + 2.0 * (depth**2).sum(axis=1)
        want += space.weight * cost
    assert want.max() > 0  # someone was near some candidate
    assert np.allclose(got, want, atol=0.05 * CONTACT_COST / 100 + 1e-2)
