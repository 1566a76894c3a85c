"""Personal space: the plan keeps clear of everyone observed, and so does the controller."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.control import build_graph
from factorgraph_nl.control.personal_space import KeepClear, person_velocities
from factorgraph_nl.graph.clearance import CONTACT_COST, clearance_costs
from factorgraph_nl.testing import corridor_world, sdc
from factorgraph_nl.world.path_config import CandidateConfig
from factorgraph_nl.world.paths import PathSet
from factorgraph_nl.world.personal_space import CONTACT_DISTANCE, PERSONAL, PersonalSpace

CONFIG = CandidateConfig(depth=2, max_paths=20, horizon_seconds=8)


def _two_ways(history: np.ndarray) -> np.ndarray:
    """Two robot futures down the corridor: straight along y = 1, or bending to y = 1.7."""
    x = 2.0 + np.arange(1, 9) * 1.0
    straight = np.column_stack([x, np.full_like(x, 1.0)])
    around = straight.copy()
    around[1:5, 1] = 1.7  # x = 4..7: the side of the corridor
    return np.stack([straight, around])


def _graph(people):
    return build_graph(
        [sdc("go", "to", "kitchen")],
        corridor_world(),
        history=[2.0, 1.0],
        people=people,
        candidates=CONFIG,
    )


def _best(graph) -> str:
    history = graph.evidence.history
    paths = PathSet.from_states(
        history, _two_ways(history), dt=1.0, depth=graph.evidence.robot.depth
    )
    return graph.with_candidates(robot=paths).best_plan_exhaustive().assignment["robot_path"]


def test_a_bystander_the_command_never_names_is_in_the_evidence():
    graph = _graph({"kim": [[5.0, 1.0]]})
    assert set(graph.evidence.personal_spaces) == {"kim"}
    assert graph.evidence.personal_spaces["kim"].soft_margin == PERSONAL
    assert "kim" not in graph.structure.people_used  # the command is not about kim


def test_a_plan_through_a_standing_bystander_loses_to_one_around_them():
    assert _best(_graph(None)) == "path 0"  # nobody there: straight is the better way
    assert _best(_graph({"kim": [[5.0, 1.0]]})) == "path 1"  # kim stands on it: go round


def test_the_clearance_factor_charges_contact_and_not_a_clear_path():
    graph = _graph({"kim": [[5.0, 1.0]]})
    factor = next(f for f in graph.factors if f.name == "clearance.robot_path")
    history = graph.evidence.history
    paths = PathSet.from_states(
        history, _two_ways(history), dt=1.0, depth=graph.evidence.robot.depth
    )
    table = graph.with_candidates(robot=paths).log_table(factor)
    assert -table[0] >= CONTACT_COST
    assert 0.0 <= -table[1] < 5.0


def test_a_walker_predicted_into_a_standing_robot_makes_standing_cost_contact():
    still = np.zeros((1, 4, 2))
    walker = PersonalSpace(np.array([[3.0, 0.0], [2.0, 0.0], [1.0, 0.0], [0.0, 0.0]]))
    away = np.array([[[0.0, 0.0], [-1.0, 0.0], [-2.0, 0.0], [-3.0, 1.0]]])
    assert clearance_costs(still, {"w": walker}, dt=1.0)[0] >= CONTACT_COST
    assert clearance_costs(away, {"w": walker}, dt=1.0)[0] < CONTACT_COST


def test_someone_who_moves_with_the_robot_is_scored_on_each_robot_future():
    # Rows (N, F, 2): the person being brought stops a metre behind wherever the robot
    # stops. Their independent forecast (walking on through the robot's stop) would make
    # every stop a contact.
    stop = np.array([[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 0.0]]])
    behind = PersonalSpace(np.array([[[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0], [1.0, 0.0]]]))
    walks_on = PersonalSpace(np.array([[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]))
    assert clearance_costs(stop, {"guest": behind}, dt=1.0)[0] < CONTACT_COST
    assert clearance_costs(stop, {"guest": walks_on}, dt=1.0)[0] >= CONTACT_COST


def test_someone_already_touching_counts_only_if_the_robot_comes_closer():
    person = PersonalSpace(np.tile([0.2, 0.0], (3, 1)))
    stay = np.zeros((1, 3, 2))
    closer = np.array([[[0.0, 0.0], [0.1, 0.0], [0.15, 0.0]]])
    assert clearance_costs(stay, {"p": person}, dt=1.0)[0] < CONTACT_COST
    assert clearance_costs(closer, {"p": person}, dt=1.0)[0] >= CONTACT_COST


FREE = KeepClear(lambda points: np.ones(len(points), bool))


def test_the_controller_stops_short_of_someone_standing_in_its_way():
    rule = KeepClear(lambda points: np.ones(len(points), bool))
    route = np.array([[0.0, 0.0], [6.0, 0.0]])
    here, kim = np.zeros(2), np.array([3.0, 0.0])
    for _ in range(60):
        step = rule.route(route, here, {"kim": (kim, np.zeros(2))}, dt=0.1)
        ahead = step[-1] - here
        here = here + ahead * min(1.0, 0.12 / max(np.linalg.norm(ahead), 1e-9))
    assert CONTACT_DISTANCE < np.linalg.norm(here - kim) < 1.0
    assert rule.last == "wait"


def test_the_controller_drives_the_route_unchanged_when_nobody_is_near():
    route = np.array([[0.0, 0.0], [6.0, 0.0]])
    far = {"kim": (np.array([0.0, 30.0]), np.zeros(2))}
    assert FREE.route(route, np.zeros(2), far, dt=0.1) is route


@pytest.mark.parametrize("wall_behind", [False, True])
def test_someone_walking_at_the_robot_never_touches_it(wall_behind):
    # The walker keeps walking straight through where the robot stands.
    if wall_behind:  # only x >= -0.2 is free: it cannot simply back off
        rule = KeepClear(lambda points: np.asarray(points)[:, 0] >= -0.2)
    else:
        rule = KeepClear(lambda points: np.ones(len(points), bool))
    here = np.zeros(2)
    walker, velocity = np.array([4.0, 0.0]), np.array([-0.8, 0.0])
    track = [walker.copy()]
    closest = np.inf
    for _ in range(100):
        seen = person_velocities({"w": np.array(track[-6:])}, 0.1)
        step = rule.route(here.reshape(1, 2), here, seen, dt=0.1)
        ahead = step[-1] - here
        here = here + ahead * min(1.0, 0.12 / max(np.linalg.norm(ahead), 1e-9))
        walker = walker + velocity * 0.1
        track.append(walker.copy())
        closest = min(closest, float(np.linalg.norm(here - walker)))
    assert closest >= CONTACT_DISTANCE


def test_a_person_who_stops_a_metre_away_is_no_reason_to_move():
    here = np.zeros(2)
    seen = {"f": (np.array([1.0, 0.0]), np.array([-0.8, 0.0]))}  # still walking, at 1 m
    step = FREE.route(here.reshape(1, 2), here, seen, dt=0.1)
    assert np.allclose(step[-1], here) and FREE.last == "wait"


def _closest_drive(route, walker, velocity, sense, steps: int, window: int) -> float:
    """Closest approach over ``steps`` observation steps of 0.1 s: the robot starts at the
    origin and drives ``route`` under the execution rule; the person walks from ``walker``
    at ``velocity``; ``sense(walker)`` is what the sensor reports (NaN: not seen); the rule
    reads the last ``window`` reports."""
    rule = KeepClear(lambda points: np.ones(len(points), bool))
    here = np.zeros(2)
    track, closest = [], np.inf
    for _ in range(steps):
        track.append(sense(walker))
        seen = person_velocities({"w": np.array(track[-window:])}, 0.1)
        step = rule.route(route, here, seen, dt=0.1)
        ahead = step[-1] - here
        here = here + ahead * min(1.0, 0.12 / max(np.linalg.norm(ahead), 1e-9))
        walker = walker + velocity * 0.1
        closest = min(closest, float(np.linalg.norm(here - walker)))
    return closest


def _noisy_closest(seed: int, walking_in: bool) -> float:
    # A sensor that sees the person with 0.1 m of noise per axis, as the simulator's
    # perception does; the robot drives at them (or they walk into it standing).
    rng = np.random.default_rng(seed)
    route = np.zeros((1, 2)) if walking_in else np.array([[0.0, 0.0], [10.0, 0.0]])
    velocity = np.array([-0.8, 0.0]) if walking_in else np.zeros(2)
    return _closest_drive(
        route,
        np.array([4.0, 0.0]),
        velocity,
        lambda walker: walker + rng.normal(0.0, 0.1, 2),
        steps=100,
        window=6,
    )


@pytest.mark.parametrize("walking_in", [False, True])
def test_a_person_seen_through_sensor_noise_is_never_touched(walking_in):
    # Without room for the noise, 4 of these 30 drives and 10 of the 30 walk-ins touched.
    closest = [_noisy_closest(seed, walking_in) for seed in range(30)]
    assert min(closest) >= CONTACT_DISTANCE


def test_a_smooth_track_has_no_position_error_and_a_shaken_one_does():
    line = {"w": np.column_stack([np.arange(6) * 0.08, np.zeros(6)])}
    shaken = {"w": line["w"] + np.random.default_rng(1).normal(0.0, 0.1, (6, 2))}
    assert person_velocities(line, 0.1)["w"][2] == 0.0
    assert 0.1 <= person_velocities(shaken, 0.1)["w"][2] <= 0.4


def _closest_with_dropouts(seed: int) -> float:
    # The robot drives east down a corridor at a person walking west at it; after three
    # sightings in a row the sensor may lose them, for 0.5-1.5 s (a track that drops out).
    rng = np.random.default_rng(seed)
    sensor = {"lost": 0, "sightings": 0}

    def sense(walker: np.ndarray) -> np.ndarray:
        if sensor["lost"] == 0 and sensor["sightings"] >= 3 and rng.random() < 0.2:
            sensor["lost"], sensor["sightings"] = int(rng.integers(5, 16)), 0
        lost = sensor["lost"]
        sensor["sightings"] += lost == 0
        sensor["lost"] = max(0, lost - 1)
        return np.full(2, np.nan) if lost else walker.copy()

    route = np.array([[0.0, 0.0], [10.0, 0.0]])
    return _closest_drive(
        route, np.array([6.0, 0.0]), np.array([-0.8, 0.0]), sense, steps=120, window=26
    )


def test_a_person_lost_from_view_a_moment_ago_is_still_kept_clear_of():
    # Someone out of sight for a second is where they were walking to; forgetting them
    # drives the robot into them (the beyond corpus's perturbed copy of "avoid Kim while
    # going to the lounge": a bystander behind the robot, lost for 1.5 s, touched at 0.11 m).
    closest = [_closest_with_dropouts(seed) for seed in range(20)]
    assert min(closest) >= CONTACT_DISTANCE


def test_a_person_lost_for_longer_is_let_go():
    track = np.vstack([[[1.0, 0.0], [1.1, 0.0]], np.full((25, 2), np.nan)])
    assert person_velocities({"w": track}, 0.1) == {}
