"""Crowds of bystanders and the robot's perception: scenario keys, simulation, trace."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.errors import FgnlError, ScenarioError
from factorgraph_nl.sim.crowd import CROWD_PREFIX, START_GAP, CrowdSpec
from factorgraph_nl.sim.perception import Perception, PerceptionSpec
from factorgraph_nl.sim.scenario import SCHEMA, Scenario, load_scenario
from factorgraph_nl.sim.simulation import Simulation
from factorgraph_nl.sim.trace import read_trace, trace_from_dict, write_trace
from factorgraph_nl.world.maps import OccupancyMap
from factorgraph_nl.world.visibility import Visibility

HOUSE = {
    "schema": SCHEMA,
    "map": "aws-small-house",
    "robot": {"at": "kitchen"},
    "people": [{"name": "guest", "at": "bedroom", "behavior": {"kind": "stay"}}],
    "seed": 3,
}


def scenario(**extra) -> Scenario:
    return Scenario.from_dict({**HOUSE, **extra})


# -- scenario keys ------------------------------------------------------------------------
def test_crowd_and_perception_keys_are_read() -> None:
    s = scenario(
        crowd={"count": 4, "seed": 9, "speed": [0.5, 0.7]},
        perception={"range": 6, "noise": 0.2, "dropout": 0.1, "dropout_seconds": 2, "seed": 1},
    )
    assert s.crowd == CrowdSpec(count=4, seed=9, speed=(0.5, 0.7))
    assert s.perception == PerceptionSpec(6.0, 0.2, 0.1, 2.0, 1)
    assert scenario().crowd is None and scenario().perception is None


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        ({"crowd": {"count": 3, "size": 2}}, "unknown crowd key 'size'"),
        ({"crowd": {"count": -1}}, "crowd.count must be a whole number"),
        ({"crowd": {"count": 2.5}}, "crowd.count must be a whole number"),
        ({"crowd": {"count": 2, "speed": [1.0, 0.5]}}, "crowd.speed must be [lowest, highest]"),
        ({"crowd": {"count": 2, "speed": 0.8}}, "crowd.speed must be [lowest, highest]"),
        ({"crowd": {"count": 2, "seed": -4}}, "fix: give crowd.seed"),
        ({"crowd": [3]}, "crowd must be a mapping"),
        ({"perception": {"range": -1}}, "perception.range must be a positive number"),
        ({"perception": {"dropout": 1.5}}, "perception.dropout is the share"),
        ({"perception": {"fov": 90}}, "unknown perception key 'fov'"),
        ({"perception": {"seed": "x"}}, "fix: give perception.seed"),
    ],
)
def test_bad_crowd_or_perception_is_a_one_line_error(extra, needle) -> None:
    with pytest.raises(ScenarioError) as caught:
        Scenario.from_dict({**HOUSE, **extra}, check_world=False)
    message = str(caught.value)
    assert needle in message and "\n" not in message and "fix:" in message
    assert isinstance(caught.value, FgnlError)


# -- crowds -------------------------------------------------------------------------------
def test_a_crowd_is_marked_started_apart_and_the_same_for_the_same_seed() -> None:
    s = scenario(crowd={"count": 8, "seed": 5})
    world = s.load_world()
    crowd = s.crowd_people(world)
    assert [p.name for p in crowd] == [f"{CROWD_PREFIX}{k}" for k in range(1, 9)]
    assert all(p.crowd and p.behavior.kind == "wander" for p in crowd)
    assert not any(p.crowd for p in s.people)  # the scenario's own people are not crowd
    starts = np.array([s.resolve(p.at, world) for p in crowd])
    others = np.vstack([starts, [s.resolve("kitchen", world)], [s.resolve("bedroom", world)]])
    gaps = np.linalg.norm(starts[:, None] - others[None], axis=-1)
    gaps[np.arange(8), np.arange(8)] = np.inf
    assert gaps.min() >= START_GAP
    assert crowd == s.crowd_people(world)
    assert crowd != replace(s, crowd=CrowdSpec(count=8, seed=6)).crowd_people(world)


def test_a_crowd_is_in_the_simulation_and_the_trace() -> None:
    s = scenario(crowd={"count": 5})
    sim = Simulation.from_scenario(s)
    for _ in range(30):
        sim.step(robot_route=sim.robot.xy)
    trace = sim.to_trace("Go.", [], "completed", map_name=s.map)
    assert trace.person_names() == sorted(["guest"] + [f"{CROWD_PREFIX}{k}" for k in range(1, 6)])
    walked = [
        np.linalg.norm(np.diff(trace.person_xy(f"{CROWD_PREFIX}{k}"), axis=0), axis=1).sum()
        for k in range(1, 6)
    ]
    assert min(walked) > 0.5  # they wander


def test_the_same_crowd_scenario_gives_the_same_trace() -> None:
    s = scenario(crowd={"count": 6}, perception={"dropout": 0.2})

    def run():
        sim = Simulation.from_scenario(s)
        for _ in range(80):
            sim.step(robot_route=sim.robot.xy)
        return sim.to_trace("Go.", [], "completed", map_name=s.map).to_json()

    assert run() == run()


# -- perception ---------------------------------------------------------------------------
def walled_room() -> Visibility:
    grid = np.zeros((20, 40), dtype=np.int8)  # 20 x 10 m at 0.5 m
    grid[:, 20] = 100  # a wall at x = 10 .. 10.5, floor to ceiling
    return Visibility(OccupancyMap.from_array(grid, resolution=0.5))


def test_perception_hides_people_behind_a_wall_and_beyond_range() -> None:
    sensor = Perception(PerceptionSpec(range=6.0, noise=0.0), walled_room(), dt=0.1)
    people = {"near": (5.0, 5.0), "behind": (12.0, 5.0), "far": (8.9, 9.0)}
    observation = sensor.observe(0.0, (2.0, 5.0), people)
    # near: 3 m, in sight; behind: 10 m... but behind the wall anyway; far: 7.6 m > 6 m
    assert observation.seen == ("near",)
    assert observation.people["near"] == (5.0, 5.0)
    wide = Perception(PerceptionSpec(range=20.0, noise=0.0), walled_room(), dt=0.1)
    assert wide.observe(0.0, (2.0, 5.0), people).seen == ("far", "near")  # wall still hides


def test_perception_noise_and_dropout_have_the_asked_size() -> None:
    spec = PerceptionSpec(range=50.0, noise=0.1, dropout=0.2, dropout_seconds=1.0, seed=4)
    sensor = Perception(spec, None, dt=0.1)
    truth = {f"p{i}": (float(i), 0.0) for i in range(10)}
    errors, seen = [], 0
    for step in range(2000):
        observation = sensor.observe(step * 0.1, (0.0, 0.0), truth)
        seen += len(observation.people)
        errors += [np.subtract(xy, truth[n]) for n, xy in observation.people.items()]
    errors = np.array(errors)
    assert 0.09 < errors.std() < 0.11 and np.abs(errors.mean()) < 0.01
    assert 0.75 < seen / 20000 < 0.85  # lost on about 20% of the steps
    again = Perception(spec, None, dt=0.1)
    assert again.observe(0.0, (0.0, 0.0), truth) == Perception(spec, None, dt=0.1).observe(
        0.0, (0.0, 0.0), truth
    )


def test_the_trace_records_seen_with_perception_and_old_traces_still_load(tmp_path) -> None:
    s = scenario(perception={"range": 3.0, "noise": 0.05})
    sim = Simulation.from_scenario(s)
    for _ in range(10):
        sim.step(robot_route=sim.robot.xy)
    trace = sim.to_trace("Go.", [], "completed", map_name=s.map)
    world = s.load_world()
    far = np.linalg.norm(s.resolve("bedroom", world) - s.resolve("kitchen", world)) > 3.0
    assert all(step.seen == (() if far else ("guest",)) for step in trace.steps)
    assert sim.tracks()["guest"].shape == sim.person_history("guest").shape
    path = tmp_path / "run.json"
    write_trace(path, trace)
    assert "seen" in json.loads(path.read_text())["steps"][0]
    assert read_trace(path) == trace
    # without perception nothing is written, and a trace without 'seen' reads as None
    plain = Simulation.from_scenario(scenario()).to_trace("Go.", [], "completed", map_name="x")
    data = plain.to_json()
    assert "seen" not in data["steps"][0]
    assert trace_from_dict(data).steps[0].seen is None


def test_a_shipped_scenario_with_a_crowd_loads(tmp_path) -> None:
    text = Path(__file__).parents[2] / "factorgraph_nl/data/scenarios/aws_go.yaml"
    yaml = text.read_text() + "crowd: {count: 3}\nperception: {range: 8}\n"
    (tmp_path / "crowd.yaml").write_text(yaml)
    loaded = load_scenario(tmp_path / "crowd.yaml")
    assert loaded.crowd.count == 3 and loaded.perception.range == 8.0
