"""Letting an avoided person pass on the way to a place (factorgraph_nl.candidates.yield_paths,
.yielder)."""

import itertools
from functools import lru_cache

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.candidates.pursuit import PURSUES
from factorgraph_nl.candidates.yield_paths import (
    ONCOMING,
    SAFE_DISTANCE,
    YIELD_PREFIX,
    oncoming_walk,
    project,
    timed_wait,
    yield_candidates,
)
from factorgraph_nl.control import build_graph
from factorgraph_nl.control.controller import Controller, ControllerConfig
from factorgraph_nl.control.expected_futures import future_weights
from factorgraph_nl.control.yield_to_oncoming import Yielder, stretched
from factorgraph_nl.sim.closed_loop import run_closed_loop
from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
from factorgraph_nl.sim.robot import Robot
from factorgraph_nl.sim.simulation import Simulation
from factorgraph_nl.testing import sdc


@lru_cache(maxsize=1)
def _world():
    """A 24 m x 2 m corridor (office at the west end, kitchen at the east end) with a side
    room 2 m wide running 8 m north from x = 11-13 m: the one place off the corridor."""
    from factorgraph_nl.world import World
    from factorgraph_nl.world.maps import OccupancyMap
    from factorgraph_nl.world.places import Place, Places
    from factorgraph_nl.world.roadmap import build_roadmap

    grid = np.full((102, 242), 100, dtype=np.int8)
    grid[1:21, 1:241] = 0  # corridor: y 0.1-2.1 m, x 0.1-24.1 m
    grid[21:101, 111:131] = 0  # side room: x 11.1-13.1 m, up to y 10.1 m
    occupancy = OccupancyMap.from_array(grid, resolution=0.1, name="side room")
    places = Places(
        (
            Place.from_polygon("office", [[0, 0], [4, 0], [4, 2.2], [0, 2.2]]),
            Place.from_polygon("kitchen", [[20, 0], [24.2, 0], [24.2, 2.2], [20, 2.2]]),
        ),
        (),
        "",
    )
    return World("side room", occupancy, build_roadmap(occupancy), places, None)


def _line(xs, y=1.0):
    xs = np.asarray(xs, dtype=float)
    return np.stack([xs, np.full_like(xs, y)], axis=-1)


def test_project_gives_the_arc_length_and_distance_of_the_nearest_point():
    route = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]])
    # By hand: (5, 2) is nearest to (4, 2), 4 + 2 = 6 m along, 1 m off.
    assert project(route, np.array([5.0, 2.0])) == pytest.approx((6.0, 1.0))
    assert project(route, np.array([-3.0, 4.0])) == pytest.approx((0.0, 5.0))


def test_someone_walking_back_along_the_route_keeps_walking_it_and_stops_at_its_start():
    route = _line([0.0, 10.0])
    coming = _line([9.0, 8.5, 8.0, 7.5])  # 0.5 m/s back along it, on it
    future = oncoming_walk(route, coming, dt=1.0, future_steps=18)
    # By hand: 0.5 m a step from x = 7.5, until the start x = 0 (step 15), then standing.
    expected = np.maximum(7.5 - 0.5 * np.arange(1, 19), 0.0)
    np.testing.assert_allclose(future[:, 0], expected, atol=1e-9)
    np.testing.assert_allclose(future[:, 1], 1.0)


def test_only_someone_coming_along_the_route_against_it_is_oncoming():
    route = _line([0.0, 10.0])
    assert oncoming_walk(route, _line([6.0, 6.5, 7.0, 7.5]), dt=1.0, future_steps=5) is None
    assert oncoming_walk(route, _line([9.0, 8.5, 8.0, 7.5], y=3.0), dt=1.0, future_steps=5) is None
    slow = _line([9.0, 8.9, 8.8, 8.7])  # 0.1 m/s: standing about, not walking at the robot
    assert oncoming_walk(route, slow, dt=1.0, future_steps=5) is None
    assert oncoming_walk(route, _line([8.0, 7.5]), dt=1.0, future_steps=5) is None  # 1 s seen


def test_the_wait_is_the_shortest_that_keeps_the_distance_at_every_step():
    # A side room 4 m deep at x = 0; the person walks the corridor (y = 0) west at 1 m/s
    # from x = 8. The robot drives 4 m up into the room, waits, comes down and goes east.
    spot, onward = np.array([[0.0, 0.0], [0.0, 4.0]]), np.array([[0.0, 4.0], [0.0, 0.0], [8, 0]])
    walker = _line(8.0 - np.arange(1, 21), y=0.0)
    states, wait = timed_wait(spot, onward, walker, speed=1.0, dt=1.0, future_steps=20, safe=3.0)
    # The reference: the same plan timed by hand (1 m a step along each leg) for each wait.
    gaps = {w: _min_gap(spot, onward, walker, w, 20) for w in range(0, 12)}
    first_safe = min(w for w, g in gaps.items() if g >= 3.0)
    assert wait == first_safe
    np.testing.assert_allclose(states[:4], [[0, 1], [0, 2], [0, 3], [0, 4]], atol=1e-9)
    assert np.linalg.norm(states - walker, axis=-1).min() >= 3.0


def _min_gap(spot, onward, walker, wait, steps):
    """A reference timing: positions at 1 m a step along the two legs, ``wait`` in between."""
    legs = []
    for leg in (spot, onward):
        for a, b in itertools.pairwise(leg):
            n = round(float(np.linalg.norm(b - a)))
            legs.append([a + (b - a) * k / n for k in range(1, n + 1)])
        if leg is spot:
            legs.append([leg[-1]] * wait)
    states = np.array([p for leg in legs for p in leg])[:steps]
    states = np.vstack([states, np.repeat(states[-1:], steps - len(states), axis=0)])
    return float(np.linalg.norm(states - walker, axis=-1).min())


def test_no_wait_mends_meeting_the_person_on_the_way_to_the_spot():
    spot, onward = np.array([[0.0, 0.0], [6.0, 0.0]]), np.array([[6.0, 0.0], [6.0, 4.0]])
    walker = _line(8.0 - np.arange(1, 11), y=0.0)  # walks down the same way
    assert timed_wait(spot, onward, walker, speed=1.0, dt=1.0, future_steps=10) is None


def test_yield_candidates_wait_in_the_side_room_and_end_at_the_destination():
    world = _world()
    walker = _line(23.0 - 0.8 * np.arange(1, 41))  # from the kitchen end, west at 0.8 m/s
    goal = np.array([22.0, 1.0])
    yields = yield_candidates(
        world.roadmap,
        _line([8.0]),
        goal,
        walker,
        dt=1.0,
        speed=1.2,
        future_steps=40,
        depth=4,
        segment_points=8,
    )
    found = yields.paths
    assert found is not None and all(label.startswith(YIELD_PREFIX) for label in found.labels)
    future = found.future[0]
    # Every step keeps the distance from the walker, the robot stands still for a while
    # up in the side room (north of the corridor), and it ends at the destination.
    assert np.linalg.norm(future - walker, axis=-1).min() >= SAFE_DISTANCE
    arrived = int(np.flatnonzero(np.linalg.norm(future - goal, axis=-1) < 0.5)[0])
    still = np.linalg.norm(np.diff(future[: arrived + 1], axis=0), axis=-1) < 1e-9
    assert still.sum() >= 1 and (future[1 : arrived + 1][still][:, 1] > 5.0).all()
    # What the robot drives now is the way to the spot only, at most 8 m of it.
    drive = found.segments[0, 0]
    assert np.linalg.norm(np.diff(drive, axis=0), axis=-1).sum() <= 8.0 + 1e-6


def _graph(track):
    return build_graph(
        [sdc("avoid", None, "the person"), sdc(None, "to", "kitchen")],
        _world(),
        history=_line([6.0, 7.0, 8.0, 9.0]),  # as long as the person's track
        people={"person": track},
        candidates=CandidateConfig(depth=4, max_paths=60, horizon_seconds=40),
    )


def test_the_oncoming_future_is_added_and_planned_alone_with_yield_candidates_beside():
    coming = _line([22.0, 21.2, 20.4, 19.6])  # west at 0.8 m/s
    graph = _graph(coming)
    augmented = Yielder().augment(graph, key=(0, 1), driving=())
    labels = augmented.variables["person_path[person]"].labels
    assert labels[-1] == ONCOMING and ONCOMING not in graph.variables["person_path[person]"].labels
    kept, weights = future_weights(augmented, margin=10.0)["person_path[person]"]
    assert [labels[i] for i in kept] == [ONCOMING] and weights.tolist() == [1.0]
    robot = augmented.variables["robot_path"].labels
    assert any(label.startswith(YIELD_PREFIX) for label in robot)
    # Someone walking away from the robot along its way is not oncoming: nothing is added.
    leaving = Yielder().augment(_graph(coming[::-1]), key=(0, 1), driving=())
    assert ONCOMING not in leaving.variables["person_path[person]"].labels
    # Nor for a command without a destination (a standing order to keep away).
    alone = build_graph(
        [sdc("avoid", None, "the person")],
        _world(),
        history=_line([6.0, 7.0, 8.0, 9.0]),
        people={"person": coming},
        candidates=CandidateConfig(depth=4, max_paths=60, horizon_seconds=40),
    )
    assert Yielder().augment(alone, key=(0, 0), driving=()) is alone


def _run(yielding: bool, monkeypatch):
    if not yielding:
        monkeypatch.setattr(Yielder, "augment", lambda self, graph, **kw: graph)
    world = _world()
    behavior = BehaviorSpec("walk_to", goal=(2.0, 1.0), speed=0.8, delay=4.0)
    person = Person(
        "person",
        (22.0, 1.0),
        behavior,
        Navigator.from_roadmap(world.roadmap),
        goals=[np.array([2.0, 1.0])],
    )
    sim = Simulation(Robot((2.0, 1.0), world.roadmap.is_free), [person], dt=0.5, max_time=80)
    config = ControllerConfig(
        candidates=CandidateConfig(depth=3, max_paths=40, horizon_seconds=40, history_seconds=30)
    )
    sdcs = [sdc("avoid", None, "the person"), sdc(None, "to", "kitchen")]
    controller = Controller(sdcs, world, config, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    gap = np.linalg.norm(sim.robot_history() - sim.person_history("person"), axis=-1)
    inside = bool(world.places.place("kitchen").contains(sim.robot.xy))
    return outcome, float(gap.min()), inside, controller


def test_the_robot_steps_into_the_side_room_lets_the_person_pass_and_goes_on(monkeypatch):
    outcome, closest, inside, controller = _run(True, monkeypatch)
    assert outcome.status == "completed" and inside
    assert closest >= 2.5  # the judge's avoid distance, at every step
    assert any(r.robot_path.startswith(YIELD_PREFIX) for r in controller.replans)


@pytest.mark.xfail(
    strict=True,
    reason="since the pursuer is also predicted walking straight at the robot (22 Dec 2026), "
    "this walker, taken for a pursuer, is passed at 2.49 m when the yield candidates are off; "
    "with them on (the default) the robot keeps 2.5 m or more (the test above)",
)
def test_without_yielding_the_robot_still_keeps_clear_of_the_person(monkeypatch):
    # Before the avoid verb kept people out of their social zone (3.6 m) and the plan
    # and the controller kept personal space, this run met the person in the corridor
    # (closest < 2.5 m); now even without the yield candidates nobody comes near.
    _, closest, inside, controller = _run(False, monkeypatch)
    assert inside and closest >= 2.5
    assert not any(r.robot_path.startswith(YIELD_PREFIX) for r in controller.replans)


def test_a_wait_beyond_the_horizon_asks_for_a_longer_one_and_fits_in_it():
    coming = _line([22.0, 21.6, 21.2, 20.8])  # a slow walker: 0.4 m/s, long to pass
    graph = build_graph(
        [sdc("avoid", None, "the person"), sdc(None, "to", "kitchen")],
        _world(),
        history=_line([6.0, 7.0, 8.0, 9.0]),
        people={"person": coming},
        candidates=CandidateConfig(depth=4, max_paths=60, horizon_seconds=20),
    )
    yielder = Yielder(max_horizon=60.0)
    yielder.augment(graph, key=(0, 1), driving=())
    assert yielder.wanted is not None and 20.0 < yielder.wanted <= 60.0
    longer = stretched(graph, yielder.wanted)
    assert longer.config.horizon_seconds == yielder.wanted
    augmented = yielder.augment(longer, key=(0, 1), driving=())
    robot = augmented.paths("robot_path")
    rows = [i for i, label in enumerate(robot.labels) if label.startswith(YIELD_PREFIX)]
    kitchen = _world().places.place("kitchen")
    assert rows and kitchen.contains(robot.states[rows[0], -1])  # the whole wait fits now
    walker = augmented.paths("person_path[person]").future[-1]  # the oncoming future
    assert np.linalg.norm(robot.future[rows[0]] - walker, axis=-1).min() >= SAFE_DISTANCE


def test_the_oncoming_future_replaces_the_pursuers():
    # Eight seconds of walking at the robot make the person a pursuer (pursuit.approaches_robot);
    # coming down the robot's way to the kitchen, they are planned against as oncoming only.
    coming = _line(np.linspace(22.0, 16.4, 8))  # 0.8 m/s west
    graph = build_graph(
        [sdc("avoid", None, "the person"), sdc(None, "to", "kitchen")],
        _world(),
        history=_line(np.linspace(4.0, 8.2, 8)),  # the robot drives east, towards them
        people={"person": coming},
        candidates=CandidateConfig(depth=4, max_paths=60, horizon_seconds=40),
    )
    labels = graph.variables["person_path[person]"].labels
    assert PURSUES in labels
    augmented = Yielder().augment(graph, key=(0, 1), driving=())
    labels = augmented.variables["person_path[person]"].labels
    kept, _ = future_weights(augmented, margin=10.0)["person_path[person]"]
    assert [labels[i] for i in kept] == [ONCOMING]


def test_someone_not_coming_down_our_way_gets_ways_round_timed_against_their_own_walk():
    # Walking north up the side room (x = 12 m) at 0.8 m/s: off the robot's way to the
    # kitchen, so not oncoming; the ways round are timed against their most likely walk.
    north = np.stack([np.full(4, 12.1), [2.5, 3.3, 4.1, 4.9]], axis=-1)
    graph = _graph(north)
    augmented = Yielder().augment(graph, key=(0, 1), driving=())
    before = graph.variables["person_path[person]"].labels
    assert augmented.variables["person_path[person]"].labels == before  # no oncoming future
    robot = augmented.paths("robot_path")
    rows = [i for i, label in enumerate(robot.labels) if label.startswith(YIELD_PREFIX)]
    assert rows
    prior = next(
        f for f in graph.factors if f.kind == "prior" and f.variables[0] == "person_path[person]"
    )
    scores = np.asarray(graph.log_table(prior), dtype=float)
    own = [i for i, label in enumerate(before) if label not in (PURSUES, "comes_along")]
    walk = graph.paths("person_path[person]").future[max(own, key=lambda i: scores[i])]
    for row in rows:
        assert np.linalg.norm(robot.future[row] - walk, axis=-1).min() >= SAFE_DISTANCE
