"""Parsing and checking a scenario's YAML mapping (the part that needs no world).

Used by :mod:`factorgraph_nl.sim.scenario`; see there for the format.
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from factorgraph_nl.errors import ScenarioError
from factorgraph_nl.fileio.yaml11 import yaml11_float
from factorgraph_nl.sim.crowd import CrowdSpec
from factorgraph_nl.sim.people import BEHAVIOR_KINDS, BehaviorSpec
from factorgraph_nl.sim.perception import PerceptionSpec
from factorgraph_nl.sim.rules import Thresholds
from factorgraph_nl.sim.simulation import DEFAULT_DT

SCHEMA = "factorgraph_nl/scenario@1"
Location = str | tuple[float, float]
_TOP_KEYS = (
    "schema",
    "map",
    "places",
    "command",
    "robot",
    "people",
    "limits",
    "judge",
    "crowd",
    "perception",
    "seed",
)
_CROWD_KEYS = ("count", "seed", "speed")
_PERCEPTION_KEYS = ("range", "noise", "dropout", "dropout_seconds", "seed")
_MAX_CROWD = 200
_PERSON_KEYS = ("name", "at", "xy", "behavior", "speaker", "vanish_at", "description")
_BEHAVIOR_KEYS = ("kind", "goal", "via", "speed", "delay", "when_reached")
_MAX_SPEED = 3.0  # m/s: faster than any walker; catches unit mistakes


@dataclass(frozen=True)
class Limits:
    """Run limits: ``max_time`` (simulated s) and the fixed simulation step ``dt`` (s).

    Both must be positive, finite numbers (a YAML file's ``limits:``, and ``run_scenario``'s
    ``max_time=``, are checked here).

    Examples
    --------
    >>> Limits()
    Limits(max_time=240.0, dt=0.1)
    >>> Limits(max_time=0)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.ScenarioError: max_time must be a positive number of seconds 0; ...
    """

    max_time: float = 240.0
    dt: float = DEFAULT_DT

    def __post_init__(self) -> None:
        for name in ("max_time", "dt"):
            value = getattr(self, name)
            ok = isinstance(value, int | float) and not isinstance(value, bool)
            if not (ok and 0 < value < float("inf")):
                raise ScenarioError(
                    f"{name} must be a positive number of seconds",
                    value=value,
                    fix=f"give {name} > 0 (the scenario's limits: {name}:)",
                )
            object.__setattr__(self, name, float(value))  # (frozen: set once, as a float)


@dataclass(frozen=True)
class PersonSpec:
    """One person of a scenario; ``crowd`` marks the bystanders a ``crowd:`` adds.

    Examples
    --------
    >>> PersonSpec("bob", "lounge", BehaviorSpec("stay")).speaker
    False
    >>> PersonSpec("ann", "lobby", BehaviorSpec("stay"), description=("woman in red",)).description
    ('woman in red',)
    """

    name: str
    at: Location
    behavior: BehaviorSpec
    speaker: bool = False
    vanish_at: float | None = None
    crowd: bool = False
    #: How people may describe them instead of naming them ("woman in the red shirt").
    description: tuple[str, ...] = ()


def scenario_fields(data: Any, base: Path, source: str) -> dict[str, Any]:
    """Check a decoded scenario mapping; the fields of its Scenario (no world needed).

    Examples
    --------
    >>> data = {"schema": SCHEMA, "robot": {"at": "lounge"}, "limits": {"max_time": 60}}
    >>> found = scenario_fields(data, Path("."), "")
    >>> found["map"], found["robot_at"], found["people"], found["limits"].max_time
    ('willow', 'lounge', (), 60.0)
    >>> scenario_fields({**data, "robot": {}}, Path("."), "")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.ScenarioError: robot start needs exactly one of 'at' (a place) or ...
    """

    src = source or None

    def fail(what: str, value: object = None, choices: Any = None, fix: str | None = None) -> None:
        raise ScenarioError(what, value=value, choices=choices, fix=fix, source=src)

    def number(
        value: Any, what: str, *, positive: bool = True, upper: float | None = None
    ) -> float:
        value = yaml11_float(value)
        ok = isinstance(value, int | float) and not isinstance(value, bool) and np.isfinite(value)
        if not ok or (positive and value <= 0) or (not positive and value < 0):
            sign = "a positive" if positive else "a non-negative"
            fail(f"{what} must be {sign} number", value, fix=f"give {what} as {sign} number")
        if upper is not None and value > upper:
            fail(f"{what} is too large", value, fix=f"give at most {upper}")
        return float(value)

    def keys(mapping: Any, allowed: tuple[str, ...], what: str) -> dict[str, Any]:
        if not isinstance(mapping, dict):
            fail(
                f"{what} must be a mapping",
                mapping,
                fix=f"write {what} as key: value pairs, e.g. {_mapping_example(what)}",
            )
        for key in mapping:
            if key not in allowed:
                fail(f"unknown {what} key", key, allowed, fix=f"use only the {what} keys listed")
        return mapping

    def location(mapping: dict[str, Any], what: str) -> Location:
        at, xy = mapping.get("at"), mapping.get("xy")
        if (at is None) == (xy is None):
            fail(
                f"{what} needs exactly one of 'at' (a place) or 'xy' ([x, y])",
                mapping,
                fix="give at: PLACE or xy: [x, y], not both",
            )
        return point(at if xy is None else xy, what)

    def point(value: Any, what: str) -> Location:
        if isinstance(value, str) and value.strip():
            return value.strip().lower()
        is_pair = isinstance(value, list | tuple) and len(value) == 2
        if is_pair:
            value = [yaml11_float(v) for v in value]
        if not is_pair or not all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in value
        ):
            fail(
                f"{what} must be a place name or [x, y]",
                value,
                fix="give a place name of the map, or two numbers [x, y] in metres",
            )
        return (float(value[0]), float(value[1]))

    if not isinstance(data, dict):
        fail(
            "scenario must be a YAML mapping",
            type(data).__name__,
            fix=f"write key: value lines, starting with schema: {SCHEMA}",
        )
    if data.get("schema") != SCHEMA:
        fail(
            "unknown scenario schema",
            data.get("schema"),
            [SCHEMA],
            fix=f"start with schema: {SCHEMA}",
        )
    keys(data, _TOP_KEYS, "scenario")
    map_ref = _map_ref(data.get("map", "willow"), base, fail)
    places = data.get("places")
    if places is not None:
        if not isinstance(places, str) or not (base / places).is_file():
            fail("places file not found", places, fix="give a path relative to the scenario file")
        places = str((base / places).resolve())
    command = data.get("command")
    if command is not None and not isinstance(command, str):
        fail("command must be a string", command, fix='quote it: command: "Go to the kitchen."')
    robot = location(keys(data.get("robot"), ("at", "xy"), "robot"), "robot start")
    people = data.get("people") or []
    if not isinstance(people, list):
        fail("people must be a list", people, fix="write each person as a '- name: ...' entry")
    specs: list[PersonSpec] = []
    for entry in people:
        entry = keys(entry, _PERSON_KEYS, "person")
        name = entry.get("name")
        if not isinstance(name, str) or not name.strip():
            fail("every person needs a name", entry, fix="add name: NAME to the person")
        name = name.strip().lower()
        if name in [s.name for s in specs]:
            fail("duplicate person name", name, fix="give every person a different name")
        what = f"person {name!r}"
        raw = keys(entry.get("behavior") or {"kind": "stay"}, _BEHAVIOR_KEYS, f"{what} behaviour")
        kind = raw.get("kind")
        if kind not in BEHAVIOR_KINDS:
            fail("unknown behaviour kind", kind, BEHAVIOR_KINDS, fix=f"give {what} a valid kind")
        if kind == "walk_to" and raw.get("goal") is None:
            fail(f"{what} walk_to needs a goal", raw, fix="add goal: PLACE or [x, y]")
        via = raw.get("via") or []
        if kind == "waypoints" and (not isinstance(via, list) or not via):
            fail(
                f"{what} waypoints needs a non-empty via list",
                via,
                fix="give via: [PLACE or [x, y], ...]",
            )
        if raw.get("when_reached") not in (None, "follow_robot"):
            fail(
                "unknown when_reached",
                raw.get("when_reached"),
                ["follow_robot"],
                fix="give when_reached: follow_robot, or leave it out",
            )
        speed = raw.get("speed")
        behavior = BehaviorSpec(
            kind=kind,
            goal=None if raw.get("goal") is None else point(raw["goal"], f"{what} goal"),
            via=tuple(point(v, f"{what} via point") for v in via),
            speed=None if speed is None else number(speed, f"{what} speed", upper=_MAX_SPEED),
            delay=number(raw.get("delay", 0), f"{what} delay", positive=False),
            when_reached=raw.get("when_reached"),
        )
        vanish = entry.get("vanish_at")
        description = entry.get("description") or ()
        if isinstance(description, str):
            description = (description,)
        if not isinstance(description, (list, tuple)) or not all(
            isinstance(d, str) and d.strip() for d in description
        ):
            fail(
                f"{what} description must be text or a list of texts",
                description,
                fix='write e.g. description: "woman in the red shirt"',
            )
        specs.append(
            PersonSpec(
                name=name,
                at=location(entry, f"{what} start"),
                behavior=behavior,
                speaker=bool(entry.get("speaker", False)),
                description=tuple(" ".join(d.lower().split()) for d in description),
                vanish_at=None
                if vanish is None
                else number(vanish, f"{what} vanish_at", positive=False),
            )
        )
    speakers = [s.name for s in specs if s.speaker]
    if len(speakers) > 1:
        fail("more than one speaker", speakers, fix="mark at most one person speaker: true")
    limits_raw = keys(data.get("limits") or {}, ("max_time", "dt"), "limits")
    limits = Limits(
        max_time=number(limits_raw.get("max_time", 240.0), "limits.max_time"),
        dt=number(limits_raw.get("dt", DEFAULT_DT), "limits.dt", upper=1.0),
    )
    judge_raw = keys(data.get("judge") or {}, tuple(f.name for f in fields(Thresholds)), "judge")
    judge = Thresholds(**{k: number(v, f"judge.{k}") for k, v in judge_raw.items()})
    seed = check_seed(data.get("seed", 0), source=src)
    crowd = None
    if data.get("crowd") is not None:
        raw = keys(data["crowd"], _CROWD_KEYS, "crowd")
        count = raw.get("count")
        if not isinstance(count, int) or isinstance(count, bool) or not 0 <= count <= _MAX_CROWD:
            fail(
                "crowd.count must be a whole number of people",
                count,
                fix=f"give crowd: {{count: N}} with 0 <= N <= {_MAX_CROWD}",
            )
        speed = raw.get("speed", [0.6, 1.0])
        ok = isinstance(speed, list | tuple) and len(speed) == 2
        low, high = (number(v, "crowd.speed", upper=_MAX_SPEED) for v in speed) if ok else (0, 0)
        if not ok or low > high:
            fail(
                "crowd.speed must be [lowest, highest] in m/s",
                speed,
                fix="give e.g. speed: [0.6, 1.0]",
            )
        crowd_seed = raw.get("seed")
        crowd_seed = (
            None
            if crowd_seed is None
            else check_seed(
                crowd_seed, source=src, fix="give crowd.seed as a whole number, 0 or more"
            )
        )
        crowd = CrowdSpec(count=count, seed=crowd_seed, speed=(low, high))
    perception = None
    if data.get("perception") is not None:
        raw = keys(data["perception"], _PERCEPTION_KEYS, "perception")
        dropout = number(raw.get("dropout", 0.0), "perception.dropout", positive=False)
        if dropout >= 1.0:
            fail(
                "perception.dropout is the share of steps a track is lost",
                dropout,
                fix="give a number from 0 up to (not including) 1, e.g. dropout: 0.05",
            )
        sensor_seed = raw.get("seed")
        perception = PerceptionSpec(
            range=number(raw.get("range", 10.0), "perception.range"),
            noise=number(raw.get("noise", 0.1), "perception.noise", positive=False, upper=5.0),
            dropout=dropout,
            dropout_seconds=number(raw.get("dropout_seconds", 1.0), "perception.dropout_seconds"),
            seed=None
            if sensor_seed is None
            else check_seed(
                sensor_seed, source=src, fix="give perception.seed as a whole number, 0 or more"
            ),
        )
    return dict(
        map=map_ref,
        robot_at=robot,
        command=command,
        places=places,
        people=tuple(specs),
        limits=limits,
        judge=judge,
        seed=seed,
        source=source,
        crowd=crowd,
        perception=perception,
    )


_MAPPING_EXAMPLES = {
    "robot": "robot: {at: lounge} or robot: {xy: [x, y]}",
    "person": "- {name: bob, at: lounge}",
    "limits": "limits: {max_time: 240, dt: 0.1}",
    "judge": "judge: {avoid_distance: 3.0}",
    "crowd": "crowd: {count: 10, seed: 0, speed: [0.6, 1.0]}",
    "perception": "perception: {range: 10, noise: 0.1, dropout: 0.05}",
}


def _mapping_example(what: str) -> str:
    if what.endswith("behaviour"):
        return "behavior: {kind: walk_to, goal: kitchen}"
    return _MAPPING_EXAMPLES.get(what, "{key: value}")


def check_seed(
    seed: Any, *, source: str | None = None, fix: str = "give seed: as a whole number, 0 or more"
) -> int:
    """A valid seed (a whole number, 0 or more) as an int; ScenarioError otherwise.

    Examples
    --------
    >>> check_seed(3)
    3
    >>> check_seed(-3)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.ScenarioError: seed must be a non-negative integer -3; fix: give seed: ...
    """
    if not isinstance(seed, numbers.Integral) or isinstance(seed, bool) or seed < 0:
        raise ScenarioError(
            "seed must be a non-negative integer", value=seed, fix=fix, source=source
        )
    return int(seed)


def _map_ref(value: Any, base: Path, fail: Any) -> str:
    from factorgraph_nl.world.maps import builtin_map_names

    names = builtin_map_names()
    if not isinstance(value, str) or not value:
        fail(
            "map must be a built-in name or a YAML path",
            value,
            names,
            fix="give a built-in name or a path relative to the scenario",
        )
    if value in names:
        return value
    path = base / value
    if not path.is_file():
        fail(
            "map not found",
            value,
            names,
            fix="give a built-in name or a path relative to the scenario",
        )
    return str(path.resolve())
