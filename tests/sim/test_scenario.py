"""Scenario files: the shipped ones load, and every kind of mistake is one clear line."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from factorgraph_nl.errors import ScenarioError
from factorgraph_nl.sim.judge import Thresholds
from factorgraph_nl.sim.scenario import (
    SCHEMA,
    builtin_scenario_names,
    builtin_scenario_path,
    default_scenario,
    load_scenario,
)

GOOD = {
    "schema": SCHEMA,
    "map": "willow",
    "command": "Follow the person to the kitchen.",
    "robot": {"at": "lounge"},
    "people": [
        {
            "name": "person",
            "at": "elevators",
            "behavior": {"kind": "walk_to", "goal": "kitchen", "speed": 0.8, "delay": 0},
        }
    ],
    "limits": {"max_time": 240},
    "seed": 0,
}


def write(tmp_path: Path, data: object, name: str = "s.yaml") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    return path


def error(tmp_path: Path, change) -> str:
    data = yaml.safe_load(yaml.safe_dump(GOOD))
    change(data)
    with pytest.raises(ScenarioError) as caught:
        load_scenario(write(tmp_path, data))
    message = str(caught.value)
    assert "\n" not in message and "s.yaml" in message, message
    return message


def test_shipped_scenarios_load_on_their_named_map() -> None:
    from factorgraph_nl.world.maps import builtin_map_names

    names = builtin_scenario_names()
    assert {"willow_default", "willow_bring_visitor", "willow_avoid", "willow_meet_me"} <= set(
        names
    )
    for name in names:
        scenario = load_scenario(builtin_scenario_path(name))
        assert scenario.command
        # scenario files are named after the map they run on
        assert scenario.map in builtin_map_names()
        assert name.split("_")[0] in scenario.map


def test_good_scenario_fields(tmp_path: Path) -> None:
    scenario = load_scenario(write(tmp_path, GOOD))
    assert scenario.robot_at == "lounge"
    assert scenario.limits.max_time == 240.0 and scenario.limits.dt == 0.1
    assert scenario.people[0].behavior.goal == "kitchen"
    assert scenario.people[0].behavior.speed == 0.8
    assert scenario.judge == Thresholds()


def test_default_scenario_takes_the_command() -> None:
    scenario = default_scenario("Go to the lounge.")
    assert scenario.command == "Go to the lounge."
    assert scenario.map == "willow" and len(scenario.people) == 1
    assert scenario.people[0].behavior.kind == "walk_to"


def test_judge_overrides_and_optional_fields(tmp_path: Path) -> None:
    data = {**GOOD, "judge": {"avoid_distance": 3.0}}
    data["people"] = [{**GOOD["people"][0], "vanish_at": 30, "speaker": True}]
    scenario = load_scenario(write(tmp_path, data))
    assert scenario.judge.avoid_distance == 3.0
    assert scenario.judge.follow_keep_fraction == 0.75
    assert scenario.people[0].vanish_at == 30.0 and scenario.people[0].speaker


def test_map_and_places_paths_are_relative_to_the_file(tmp_path: Path) -> None:
    from factorgraph_nl.world.maps import builtin_map_path
    from factorgraph_nl.world.places import builtin_places_path

    folder = tmp_path / "maps"
    folder.mkdir()
    source = builtin_map_path("willow")
    for item in source.parent.iterdir():
        (folder / item.name).write_bytes(item.read_bytes())
    (folder / "my.places.yaml").write_bytes(builtin_places_path("willow").read_bytes())
    data = {**GOOD, "map": f"maps/{source.name}", "places": "maps/my.places.yaml"}
    scenario = load_scenario(write(tmp_path, data))
    assert scenario.map == str((folder / source.name).resolve())
    assert scenario.places == str((folder / "my.places.yaml").resolve())


def test_unknown_schema(tmp_path: Path) -> None:
    message = error(tmp_path, lambda d: d.update(schema="factorgraph_nl/scenario@2"))
    assert "unknown scenario schema 'factorgraph_nl/scenario@2'" in message
    assert SCHEMA in message


def test_unknown_place(tmp_path: Path) -> None:
    message = error(tmp_path, lambda d: d["people"][0]["behavior"].update(goal="bakery"))
    assert "unknown place 'bakery'" in message and "kitchen" in message
    message = error(tmp_path, lambda d: d.update(robot={"at": "attic"}))
    assert "unknown place 'attic'" in message


def test_start_inside_a_wall_or_off_the_map(tmp_path: Path) -> None:
    message = error(tmp_path, lambda d: d.update(robot={"xy": [0.05, 0.05]}))
    assert "robot start is inside a wall or off the map [0.05, 0.05]" in message
    message = error(tmp_path, lambda d: d.update(robot={"xy": [-50, 3]}))
    assert "[-50.0, 3.0]" in message
    message = error(
        tmp_path, lambda d: d["people"][0].pop("at") and d["people"][0].update(xy=[0.05, 0.05])
    )
    assert "start of person 'person' is inside a wall" in message


def test_unknown_behaviour_kind_lists_the_valid_ones(tmp_path: Path) -> None:
    message = error(tmp_path, lambda d: d["people"][0]["behavior"].update(kind="dance"))
    assert "unknown behaviour kind 'dance'" in message
    for kind in ("stay", "walk_to", "waypoints", "wander", "approach_robot", "follow_robot"):
        assert kind in message


def test_bad_numbers(tmp_path: Path) -> None:
    message = error(tmp_path, lambda d: d["people"][0]["behavior"].update(speed=-1))
    assert "person 'person' speed must be a positive number -1" in message
    assert "delay" in error(tmp_path, lambda d: d["people"][0]["behavior"].update(delay=-2))
    assert "max_time" in error(tmp_path, lambda d: d.update(limits={"max_time": 0}))
    assert "limits.dt" in error(tmp_path, lambda d: d.update(limits={"dt": "fast"}))
    assert "seed" in error(tmp_path, lambda d: d.update(seed=-3))
    assert "judge.avoid_distance" in error(
        tmp_path, lambda d: d.update(judge={"avoid_distance": -1})
    )


def test_duplicate_names_and_two_speakers(tmp_path: Path) -> None:
    twin = {"name": "Person", "at": "lounge"}
    message = error(tmp_path, lambda d: d["people"].append(twin))
    assert "duplicate person name 'person'" in message

    def two_speakers(d):
        d["people"][0]["speaker"] = True
        d["people"].append({"name": "bob", "at": "lounge", "speaker": True})

    assert "more than one speaker" in error(tmp_path, two_speakers)


def test_unknown_keys_and_missing_parts(tmp_path: Path) -> None:
    message = error(tmp_path, lambda d: d["people"][0]["behavior"].update(sped=1))
    assert "unknown person 'person' behaviour key 'sped'" in message and "speed" in message
    assert "walk_to needs a goal" in error(
        tmp_path, lambda d: d["people"][0]["behavior"].pop("goal")
    )
    assert "exactly one of 'at'" in error(tmp_path, lambda d: d.update(robot={}))
    assert "when_reached" in error(
        tmp_path, lambda d: d["people"][0]["behavior"].update(when_reached="wave")
    )
    assert "map not found 'nowhere.yaml'" in error(tmp_path, lambda d: d.update(map="nowhere.yaml"))


def test_malformed_yaml_and_missing_file(tmp_path: Path) -> None:
    path = write(tmp_path, "schema: [unclosed\nmap: willow\n")
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    assert "not valid YAML at line" in str(caught.value) and "\n" not in str(caught.value)
    with pytest.raises(ScenarioError, match="not found"):
        load_scenario(tmp_path / "missing.yaml")
    with pytest.raises(ScenarioError, match="must be a YAML mapping"):
        load_scenario(write(tmp_path, "- just a list\n"))


def test_a_shipped_scenario_loads_by_name_from_anywhere(tmp_path, monkeypatch) -> None:
    from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario

    monkeypatch.chdir(tmp_path)  # no clone around: the installed data is found by name
    by_name = load_scenario("aws_go", check_world=False)
    assert by_name.source == str(builtin_scenario_path("aws_go"))
    assert load_scenario("aws_go.yaml", check_world=False).command == by_name.command


def test_a_missing_scenario_lists_the_shipped_ones(tmp_path) -> None:
    from factorgraph_nl.errors import ScenarioError
    from factorgraph_nl.sim.scenario import load_scenario

    with pytest.raises(ScenarioError, match=r"not found .*valid choices: aws_avoid, .*willow_go"):
        load_scenario(tmp_path / "nope.yaml")
    (tmp_path / "aws_go.yaml").write_text(
        "schema: factorgraph_nl/scenario@1\nrobot: {xy: [1, 1]}\n"
    )
    mine = load_scenario(tmp_path / "aws_go.yaml", check_world=False)  # a real file wins
    assert mine.source == str(tmp_path / "aws_go.yaml")


def _two_rooms(tmp_path):
    # Two 4 m x 4 m rooms side by side at 0.1 m per pixel, a wall between them, no door;
    # the robot's roadmap is in the west one (places must be reachable: only it has one).
    import numpy as np

    pixels = np.full((40, 81), 254, dtype=np.uint8)
    pixels[:, 40] = 0
    pixels[[0, -1], :] = 0
    pixels[:, [0, -1]] = 0
    header = f"P5\n{pixels.shape[1]} {pixels.shape[0]}\n255\n".encode()
    (tmp_path / "rooms.pgm").write_bytes(header + pixels.tobytes())
    (tmp_path / "rooms.yaml").write_text(
        "image: rooms.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    (tmp_path / "rooms.places.yaml").write_text(
        "schema: factorgraph_nl/places@1\nplaces:\n"
        "  - {name: west room, aliases: [lab], center: [2.0, 2.0], radius: 1.0}\n"
    )


def _scenario_with(tmp_path, person: str) -> str:
    path = tmp_path / "s.yaml"
    path.write_text(
        "schema: factorgraph_nl/scenario@1\nmap: rooms.yaml\ncommand: Go to the west room.\n"
        f"robot: {{xy: [1.5, 1.5]}}\npeople:\n  - {person}\n"
    )
    return str(path)


def test_a_person_named_like_a_place_is_refused(tmp_path) -> None:
    from factorgraph_nl.errors import ScenarioError
    from factorgraph_nl.sim.scenario import load_scenario

    _two_rooms(tmp_path)
    person = "{name: Lab, xy: [2.5, 2.5], behavior: {kind: stay}}"
    with pytest.raises(ScenarioError, match=r"has the name of a place 'lab'.*'west room'"):
        load_scenario(_scenario_with(tmp_path, person))


def test_a_goal_the_person_cannot_walk_to_is_refused(tmp_path) -> None:
    from factorgraph_nl.errors import ScenarioError
    from factorgraph_nl.sim.scenario import load_scenario

    _two_rooms(tmp_path)
    walks = "{name: bob, xy: [2.5, 2.5], behavior: {kind: walk_to, goal: [%s]}}"
    assert load_scenario(_scenario_with(tmp_path, walks % "1.0, 3.0")).people[0].name == "bob"
    with pytest.raises(ScenarioError, match=r"'bob' cannot walk to their goal \[6.0, 2.0\]"):
        load_scenario(_scenario_with(tmp_path, walks % "6.0, 2.0"))  # free, behind the wall


def test_person_description_is_optional_text_or_list() -> None:
    from factorgraph_nl.sim.scenario import SCHEMA, Scenario

    def people(description: object) -> dict:
        person = {"name": "ann", "xy": [5, 5], "description": description}
        return {"schema": SCHEMA, "map": "willow", "robot": {"xy": [1, 2]}, "people": [person]}

    one = Scenario.from_dict(people("Woman in the  Red shirt"), check_world=False)
    assert one.people[0].description == ("woman in the red shirt",)
    two = Scenario.from_dict(people(["man with the cart", "porter"]), check_world=False)
    assert two.people[0].description == ("man with the cart", "porter")
    with pytest.raises(ScenarioError, match="description must be text"):
        Scenario.from_dict(people(3), check_world=False)
