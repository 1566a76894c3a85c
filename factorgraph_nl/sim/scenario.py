"""Scenario files (docs/formats.md, schema ``factorgraph_nl/scenario@1``): load and validate.

::

    schema: factorgraph_nl/scenario@1
    map: willow                  # built-in name, or a path relative to this file
    places: willow.places.yaml   # optional; relative to this file
    command: "Follow the person to the kitchen."      # optional; `fgnl run COMMAND` overrides
    robot: {at: lounge}          # a place name, or xy: [x, y]
    people:
      - name: person
        at: elevators            # or xy: [x, y]
        speaker: false           # optional; at most one speaker ("me")
        vanish_at: 30            # optional: disappears at t = 30 s
        behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 0, when_reached: follow_robot}
    limits: {max_time: 240, dt: 0.1}   # simulated seconds; dt is the fixed simulation step
    judge: {avoid_distance: 3.0}       # optional overrides of the judge's thresholds
    crowd: {count: 10, seed: 3, speed: [0.6, 1.0]}   # optional bystanders (sim/crowd.py)
    perception: {range: 10, noise: 0.1, dropout: 0.05, dropout_seconds: 1, seed: 0}
                                       # optional: the robot sees only this (sim/perception.py)
    seed: 0

Behaviour keys: ``kind`` (see :data:`~factorgraph_nl.sim.people.BEHAVIOR_KINDS`), ``goal``
(walk_to: place or [x, y]), ``via`` (waypoints: list of places or [x, y]), ``speed`` (m/s,
default 0.8; follow_robot 1.2), ``delay`` (s), ``when_reached`` (only ``follow_robot``).
Every problem is a one-line :class:`~factorgraph_nl.errors.ScenarioError`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from factorgraph_nl.errors import FgnlError, ScenarioError, UnknownNameError
from factorgraph_nl.sim._scenario_parse import (
    SCHEMA,
    Limits,
    Location,
    PersonSpec,
    check_seed,
    scenario_fields,
)
from factorgraph_nl.sim.crowd import CROWD_PREFIX, CrowdSpec, crowd_starts
from factorgraph_nl.sim.people import BehaviorSpec
from factorgraph_nl.sim.perception import PerceptionSpec
from factorgraph_nl.sim.rules import Thresholds

__all__ = [
    "DEFAULT_SCENARIO",
    "SCHEMA",
    "Limits",
    "PersonSpec",
    "Scenario",
    "builtin_scenario_names",
    "builtin_scenario_path",
    "check_seed",
    "default_scenario",
    "load_scenario",
    "parse_scenario",
]

#: The shipped scenario ``default_scenario`` starts from.
DEFAULT_SCENARIO = "willow_default"
_SCENARIO_DIR = Path(__file__).resolve().parent.parent / "data" / "scenarios"


@dataclass(frozen=True)
class Scenario:
    """A validated scenario; ``map`` is a built-in name or an absolute YAML path.

    Examples
    --------
    >>> s = Scenario.from_dict({"schema": SCHEMA, "map": "willow", "robot": {"xy": [1, 2]}},
    ...                        check_world=False)
    >>> s.robot_at, s.limits.dt, s.people
    ((1.0, 2.0), 0.1, ())
    """

    map: str
    robot_at: Location
    command: str | None = None
    places: str | None = None
    people: tuple[PersonSpec, ...] = ()
    limits: Limits = field(default_factory=Limits)
    judge: Thresholds = field(default_factory=Thresholds)
    seed: int = 0
    source: str = ""
    crowd: CrowdSpec | None = None
    perception: PerceptionSpec | None = None

    @classmethod
    def from_dict(
        cls,
        data: Any,
        *,
        base_dir: str | Path | None = None,
        source: str = "",
        world: Any = None,
        check_world: bool = True,
    ) -> Scenario:
        """Validate a decoded scenario; with ``check_world`` also check it against its world.

        Parameters
        ----------
        data : object
            The decoded YAML.
        base_dir : path, optional
            Folder that relative ``map`` and ``places`` paths start from (default: cwd).
        source : str
            Shown in error messages.
        world : World, optional
            Check against this world instead of loading the scenario's.
        check_world : bool
            Whether to check place names and free starts (needs the world).

        Examples
        --------
        >>> Scenario.from_dict({"schema": SCHEMA, "robot": {"at": "lounge"}}).map
        'willow'
        """
        scenario = parse_scenario(data, Path(base_dir) if base_dir else Path.cwd(), source)
        if check_world:
            scenario.validate(scenario.load_world() if world is None else world)
        return scenario

    @property
    def speaker(self) -> str | None:
        """The name of the person "me" refers to, if any (pass it to the judge).

        Examples
        --------
        >>> Scenario(map="willow", robot_at="lounge", people=(
        ...     PersonSpec("bob", "lounge", BehaviorSpec("stay"), speaker=True),)).speaker
        'bob'
        """
        return next((person.name for person in self.people if person.speaker), None)

    def crowd_people(self, world: Any) -> tuple[PersonSpec, ...]:
        """The ``crowd:``'s bystanders as people (none without it): ``bystander_1``, ...,
        marked ``crowd=True``, wandering between the map's places
        (:mod:`factorgraph_nl.sim.crowd`).

        Examples
        --------
        >>> scenario = replace(default_scenario(), crowd=CrowdSpec(count=3, seed=1))
        >>> crowd = scenario.crowd_people(scenario.load_world())
        >>> [(p.name, p.crowd, p.behavior.kind) for p in crowd][:2]
        [('bystander_1', True, 'wander'), ('bystander_2', True, 'wander')]
        """
        if self.crowd is None:
            return ()
        taken = [self.resolve(self.robot_at, world)]
        taken += [self.resolve(person.at, world) for person in self.people]
        places = tuple(place.name for place in world.places.places)
        return tuple(
            PersonSpec(
                f"{CROWD_PREFIX}{k}",
                xy,
                BehaviorSpec("wander", via=places, speed=speed),
                crowd=True,
            )
            for k, (xy, speed) in enumerate(
                crowd_starts(self.crowd, self.seed, world, taken), start=1
            )
        )

    def with_crowd(self, world: Any) -> Scenario:
        """This scenario with its crowd added to ``people`` (and ``crowd`` cleared).

        Examples
        --------
        >>> scenario = replace(default_scenario(), crowd=CrowdSpec(count=2))
        >>> full = scenario.with_crowd(scenario.load_world())
        >>> [p.name for p in full.people], full.crowd
        (['person', 'bystander_1', 'bystander_2'], None)
        """
        crowd = self.crowd_people(world)
        return replace(self, people=tuple(self.people) + crowd, crowd=None)

    def load_world(self) -> Any:
        """The scenario's :class:`~factorgraph_nl.world.World` (cached per map and places).

        Examples
        --------
        >>> Scenario(map="willow", robot_at="lounge").load_world().name
        'willow'
        """
        from factorgraph_nl.world import load_world

        try:
            return load_world(self.map, places=self.places)
        except FgnlError as err:
            # One line: the world's own problem (naming the map or image file), then
            # which scenario it came from.
            raise ScenarioError(
                f"the scenario's world cannot be loaded: {err.what}",
                value=err.value,
                choices=err.choices,
                fix=err.fix,
                source=", from ".join(filter(None, (err.source, self.source))) or None,
            ) from None

    def resolve(self, location: Location, world: Any) -> np.ndarray:
        """A location in metres: a place's reachable free point, or the given (x, y).

        Examples
        --------
        >>> scenario = Scenario(map="willow", robot_at="lounge")
        >>> world = scenario.load_world()
        >>> bool(world.places.place("lounge").contains(scenario.resolve("lounge", world)))
        True
        >>> scenario.resolve((1.0, 2.0), world).tolist()
        [1.0, 2.0]
        """
        if isinstance(location, str):
            return np.asarray(world.roadmap.free_point_in(self._place(location, world)), float)
        return np.asarray(location, dtype=float)

    def _place(self, name: str, world: Any) -> Any:
        try:
            return world.places.place(name)
        except FgnlError:
            raise ScenarioError(
                "unknown place",
                value=name,
                choices=world.places.names(),
                fix="use a place of the places file",
                source=self.source or None,
            ) from None

    def validate(self, world: Any) -> None:
        """Check place names and that every start is in free space of ``world``.

        Examples
        --------
        >>> scenario = Scenario(map="willow", robot_at=(0.05, 0.05))
        >>> scenario.validate(scenario.load_world())
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.ScenarioError: robot start is inside a wall or off the map ...
        """

        def check_free(what: str, where: Location, free: Any) -> None:
            if isinstance(where, str):
                self._place(where, world)
                return
            if not bool(np.asarray(free(np.asarray([where], dtype=float))).reshape(-1)[0]):
                raise ScenarioError(
                    f"{what} is inside a wall or off the map",
                    value=list(where),
                    fix="choose a point in free space (or a place name)",
                    source=self.source or None,
                )

        check_free("robot start", self.robot_at, world.roadmap.is_free)
        for person in self.people:
            try:
                clash = world.places.place(person.name)
            except UnknownNameError:
                clash = None
            if clash is not None:
                # "Go to the kitchen" would then ground to the person as well as the place.
                raise ScenarioError(
                    "a person has the name of a place",
                    value=person.name,
                    fix=f"rename the person (place {clash.name!r} is called that)",
                    source=self.source or None,
                )
            check_free(f"start of person {person.name!r}", person.at, world.map.is_free)
            goals = (person.behavior.goal,) if person.behavior.goal is not None else ()
            for goal in goals + person.behavior.via:
                check_free(f"goal of person {person.name!r}", goal, world.map.is_free)
            self._check_walk(person, goals + person.behavior.via, world)

    def _check_walk(self, person: PersonSpec, goals: tuple, world: Any) -> None:
        # People walk the roadmap's routes: a goal it cannot route to would leave them
        # standing at their start for the whole run, silently.
        here = self.resolve(person.at, world)
        for goal in goals:
            there = self.resolve(goal, world)
            try:
                world.roadmap.route(here, there)
            except FgnlError as err:
                raise ScenarioError(
                    f"person {person.name!r} cannot walk to their goal",
                    value=goal if isinstance(goal, str) else list(goal),
                    fix=f"choose a goal reachable from their start ({err.what})",
                    source=self.source or None,
                ) from None
            here = there


def parse_scenario(data: Any, base: Path, source: str) -> Scenario:
    """Check a decoded scenario mapping and build the Scenario (no world needed).

    Examples
    --------
    >>> data = {"schema": SCHEMA, "robot": {"at": "lounge"}, "limits": {"max_time": 60}}
    >>> scenario = parse_scenario(data, Path("."), "")
    >>> scenario.map, scenario.robot_at, scenario.people, scenario.limits.max_time
    ('willow', 'lounge', (), 60.0)
    """
    return Scenario(**scenario_fields(data, base, source))


def load_scenario(path: str | Path, *, world: Any = None, check_world: bool = True) -> Scenario:
    """Read and validate a scenario file (paths inside it are relative to it).

    ``path`` may also be the name of a shipped scenario (:func:`builtin_scenario_names`, e.g.
    ``"aws_go"``) when no such file exists: installed users have no clone to point into.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> bad = pathlib.Path(tempfile.mkdtemp()) / "bad.yaml"
    >>> _ = bad.write_text("schema: factorgraph_nl/scenario@1\\nrobot: {xy: [1, 1]}\\n"
    ...     "people: [{name: bob, xy: [2, 2], behavior: {kind: dance}}]\\n")
    >>> try:
    ...     load_scenario(bad, check_world=False)
    ... except ScenarioError as err:
    ...     print(err)
    unknown behaviour kind 'dance' (in .../bad.yaml); valid choices: approach_robot, ...
    """
    source = str(path)
    shipped = _SCENARIO_DIR / f"{Path(source).stem}.yaml"
    if not Path(path).exists() and source in (shipped.stem, shipped.name) and shipped.is_file():
        path = source = str(shipped)  # a shipped scenario by name: "aws_go"
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ScenarioError(
            "scenario file not found",
            value=source,
            choices=builtin_scenario_names(),
            fix="check the path, or name a shipped scenario",
        ) from None
    except (OSError, UnicodeDecodeError) as err:
        raise ScenarioError(
            "cannot read the scenario file", value=str(err), source=source
        ) from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise ScenarioError(
            f"scenario is not valid YAML{where}",
            value=str(getattr(err, "problem", None) or err),
            source=source,
            fix="fix the YAML syntax",
        ) from None
    return Scenario.from_dict(
        data, base_dir=Path(path).parent, source=source, world=world, check_world=check_world
    )


def default_scenario(command: str | None = None) -> Scenario:
    """The scenario ``fgnl run COMMAND`` uses without ``--scenario``: Willow, one walking person.

    Examples
    --------
    >>> default_scenario("Follow the person.").people[0].behavior.kind
    'walk_to'
    """
    scenario = load_scenario(builtin_scenario_path(DEFAULT_SCENARIO))
    return replace(scenario, command=command if command is not None else scenario.command)


def builtin_scenario_names() -> list[str]:
    """The scenarios shipped under ``factorgraph_nl/data/scenarios`` (file stems).

    Examples
    --------
    >>> DEFAULT_SCENARIO in builtin_scenario_names()
    True
    """
    return sorted(p.stem for p in _SCENARIO_DIR.glob("*.yaml"))


def builtin_scenario_path(name: str) -> Path:
    """The file of a shipped scenario.

    Examples
    --------
    >>> builtin_scenario_path(DEFAULT_SCENARIO).name
    'willow_default.yaml'
    """
    path = _SCENARIO_DIR / f"{name}.yaml"
    if not path.is_file():
        raise ScenarioError(
            "unknown built-in scenario", value=name, choices=builtin_scenario_names()
        )
    return path
