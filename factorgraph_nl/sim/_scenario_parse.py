"""Parsing and checking a scenario's YAML mapping (the part that needs no world).

Used by :mod:`factorgraph_nl.sim.scenario`; see there for the format.
"""

from __future__ import annotations

import numbers
from dataclasses import fields
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.errors import ScenarioError
from factorgraph_nl.fileio.yaml11 import yaml11_float
from factorgraph_nl.sim.people import BEHAVIOR_KINDS, BehaviorSpec
from factorgraph_nl.sim.rules import Thresholds
from factorgraph_nl.sim.simulation import DEFAULT_DT

if TYPE_CHECKING:
    from factorgraph_nl.sim.scenario import Scenario

SCHEMA = "factorgraph_nl/scenario@1"
Location = str | tuple[float, float]
_TOP_KEYS = ("schema", "map", "places", "command", "robot", "people", "limits", "judge", "seed")
_PERSON_KEYS = ("name", "at", "xy", "behavior", "speaker", "vanish_at")
_BEHAVIOR_KEYS = ("kind", "goal", "via", "speed", "delay", "when_reached")
_MAX_SPEED = 3.0  # m/s: faster than any walker; catches unit mistakes


def parse_scenario(data: Any, base: Path, source: str) -> Scenario:
    """Check a decoded scenario mapping and build the Scenario (no world needed).

    Examples
    --------
    >>> data = {"schema": SCHEMA, "robot": {"at": "lounge"}, "limits": {"max_time": 60}}
    >>> scenario = parse_scenario(data, Path("."), "")
    >>> scenario.map, scenario.robot_at, scenario.people, scenario.limits.max_time
    ('willow', 'lounge', (), 60.0)
    >>> parse_scenario({**data, "robot": {}}, Path("."), "")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.ScenarioError: robot start needs exactly one of 'at' (a place) or ...
    """
    from factorgraph_nl.sim.scenario import Limits, PersonSpec, Scenario  # (circular at import)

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
        specs.append(
            PersonSpec(
                name=name,
                at=location(entry, f"{what} start"),
                behavior=behavior,
                speaker=bool(entry.get("speaker", False)),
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
    return Scenario(
        map=map_ref,
        robot_at=robot,
        command=command,
        places=places,
        people=tuple(specs),
        limits=limits,
        judge=judge,
        seed=seed,
        source=source,
    )


_MAPPING_EXAMPLES = {
    "robot": "robot: {at: lounge} or robot: {xy: [x, y]}",
    "person": "- {name: bob, at: lounge}",
    "limits": "limits: {max_time: 240, dt: 0.1}",
    "judge": "judge: {avoid_distance: 3.0}",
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
