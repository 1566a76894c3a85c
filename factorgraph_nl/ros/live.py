"""The controller on live observations: what the ROS node runs, with no ROS in it.

:class:`LiveRun` is the node's one way into the core. It parses a command (a bad one raises
the same one-line :class:`~factorgraph_nl.errors.FgnlError` as ``fgnl run``), and then, on
every tick, takes the latest observation (the robot's position and the people's) and asks
the controller for the route to drive. The controller is the simulator's own; it reads its
observations from a :class:`LiveScene`, which keeps the history of what was observed, one row
per tick, where a simulation would keep what it simulated. The robot is not moved by the
scene: the route goes out as a plan and a goal, and the next observation says where the
robot got to.

Examples
--------
>>> from factorgraph_nl.world import load_world
>>> world = load_world("willow")
>>> run = LiveRun(world, "Go to the kitchen.", robot=(30.0, 50.0))
>>> update = run.tick((30.0, 50.0), {})
>>> update.new_plan, run.status
(True, 'running')
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError

__all__ = ["LiveRun", "LiveScene", "Update"]


class _Seen:
    """One tracked thing's latest position (what the controller reads as ``.xy``)."""

    def __init__(self, xy: np.ndarray) -> None:
        self.xy = np.asarray(xy, dtype=float)
        self.present = True


class LiveScene:
    """Observations in the form the controller reads a simulation in.

    One row per tick of ``dt`` seconds: the robot's observed position and every person's
    (NaN while unseen). :meth:`observe` sets the latest observation; :meth:`step` (called
    by the controller once per tick, with the route it wants driven) records it and keeps
    the route. A person seen once and then lost stays at their last position for
    ``forget_after`` seconds, then counts as gone.

    Examples
    --------
    >>> scene = LiveScene((0.0, 0.0), dt=0.5)
    >>> scene.observe((1.0, 0.0), {"bob": (4.0, 0.0)})
    >>> _ = scene.step(robot_route=np.zeros((2, 2)))
    >>> scene.robot_history().tolist(), scene.person_history("bob").tolist(), scene.time
    ([[0.0, 0.0], [1.0, 0.0]], [[nan, nan], [4.0, 0.0]], 0.5)
    """

    def __init__(
        self,
        robot: tuple[float, float],
        people: Mapping[str, tuple[float, float]] | None = None,
        *,
        dt: float = 0.1,
        max_time: float = 600.0,
        forget_after: float = 2.0,
    ) -> None:
        self.dt = float(dt)
        self.max_time = float(max_time)
        self.forget_after = float(forget_after)
        self.step_count = 0
        self.robot = _Seen(np.asarray(robot, dtype=float))
        self.people: dict[str, _Seen] = {}
        self.last_move = None
        self.route: np.ndarray | None = None
        self._robot = [self.robot.xy.copy()]
        self._people: dict[str, list[np.ndarray]] = {}
        self._last_seen: dict[str, int] = {}
        self._pending: dict[str, np.ndarray] = {}
        self.observe(robot, people or {})
        self._record_people()

    @property
    def time(self) -> float:
        """Seconds since the command, counted in ticks.

        Examples
        --------
        >>> LiveScene((0.0, 0.0)).time
        0.0
        """
        return round(self.step_count * self.dt, 9)

    @property
    def timed_out(self) -> bool:
        """Whether ``max_time`` has passed since the command.

        Examples
        --------
        >>> LiveScene((0.0, 0.0), max_time=1.0).timed_out
        False
        """
        return self.time >= self.max_time - 1e-9

    def observe(
        self, robot: tuple[float, float], people: Mapping[str, tuple[float, float]]
    ) -> None:
        """Set the latest observation (recorded at the next :meth:`step`).

        Examples
        --------
        >>> scene = LiveScene((0.0, 0.0))
        >>> scene.observe((2.0, 0.0), {})
        >>> scene.robot.xy.tolist()
        [2.0, 0.0]
        """
        self.robot.xy = np.asarray(robot, dtype=float)
        self._pending = {name: np.asarray(xy, dtype=float) for name, xy in people.items()}

    def _record_people(self) -> None:
        rows = len(self._robot)
        for name, xy in self._pending.items():
            if name not in self._people:
                self._people[name] = [np.full(2, np.nan)] * (rows - 1)
                self.people[name] = _Seen(xy)
            self.people[name].xy = xy
            self.people[name].present = True
            self._last_seen[name] = rows - 1
        for name, track in self._people.items():
            if name in self._pending:
                track.append(self._pending[name].copy())
                continue
            unseen = (rows - 1 - self._last_seen[name]) * self.dt
            person = self.people[name]
            person.present = unseen <= self.forget_after
            track.append(person.xy.copy() if person.present else np.full(2, np.nan))

    def step(
        self,
        dt: float | None = None,
        robot_route: Any = None,
        *,
        active_sdc: int = 0,
        plan_cost: float | None = None,
    ) -> None:
        """Record the latest observation as the next row; keep the route to drive.

        Examples
        --------
        >>> scene = LiveScene((0.0, 0.0))
        >>> scene.step(robot_route=np.ones((2, 2)))
        >>> scene.step_count, scene.route.shape
        (1, (2, 2))
        """
        del dt, active_sdc, plan_cost  # the controller's bookkeeping: a trace's, not ours
        self.route = robot_route
        self.step_count += 1
        self._robot.append(self.robot.xy.copy())
        self._record_people()

    def robot_history(self) -> np.ndarray:
        """The robot's observed positions, one row per tick, shape (T, 2).

        Examples
        --------
        >>> LiveScene((1.0, 2.0)).robot_history().tolist()
        [[1.0, 2.0]]
        """
        return np.array(self._robot)

    def person_history(self, name: str) -> np.ndarray:
        """A person's observed positions, shape (T, 2); NaN while unseen.

        Examples
        --------
        >>> LiveScene((0.0, 0.0), {"bob": (1.0, 1.0)}).person_history("bob").tolist()
        [[1.0, 1.0]]
        """
        return np.array(self._people[name]).reshape(-1, 2)

    def people_history(self) -> dict[str, np.ndarray]:
        """Every person's history (see :meth:`person_history`).

        Examples
        --------
        >>> list(LiveScene((0.0, 0.0), {"bob": (1.0, 1.0)}).people_history())
        ['bob']
        """
        return {name: self.person_history(name) for name in self._people}


def _check_phrases(
    parsed: Any,
    world: Any,
    robot: tuple[float, float],
    people: Mapping[str, tuple[float, float]],
    speaker: str | None,
) -> None:
    """Raise UnknownNameError when a landmark phrase matches no place, object or person seen."""
    from types import SimpleNamespace

    from factorgraph_nl.errors import UnknownNameError
    from factorgraph_nl.first_step import scenario_graph

    seen = SimpleNamespace(
        robot_at=robot,
        people=[SimpleNamespace(name=n, at=xy, speaker=n == speaker) for n, xy in people.items()],
        resolve=lambda at, _world: np.asarray(at, dtype=float),
    )
    try:
        scenario_graph(parsed, seen, world)
    except UnknownNameError as err:
        raise UnknownNameError(
            err.what,
            value=err.value,
            choices=err.choices,
            fix="name a place of the places file, or a person on the people topic "
            "(a marker's text; unnamed people are person_1, person_2, ...)",
        ) from None


@dataclass(frozen=True)
class Update:
    """What one tick produced: the route to drive and whether it is a new plan.

    Examples
    --------
    >>> Update(None, False).new_plan
    False
    """

    route: np.ndarray | None
    new_plan: bool


class LiveRun:
    """One command followed on live observations (see the module docstring).

    Parameters
    ----------
    world : World
        The map, roadmap and places.
    command : str
        The command in words; a bad one raises FgnlError (one line) here.
    robot : (x, y)
        Where the robot is when the command comes.
    people : mapping, optional
        Who is seen then, name -> (x, y).
    dt : float
        The tick (s) at which :meth:`tick` is called.
    backend, max_time, speaker :
        The inference backend (default: the controller's), a time limit (s), and the name of
        the person who speaks (who "me" is), if any.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> LiveRun(load_world("willow"), "Go to the zoo.", robot=(30.0, 50.0))
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: nothing in the world matches 'the zoo'; ...
    """

    def __init__(
        self,
        world: Any,
        command: str,
        *,
        robot: tuple[float, float],
        people: Mapping[str, tuple[float, float]] | None = None,
        dt: float = 0.1,
        backend: str | None = None,
        max_time: float = 600.0,
        speaker: str | None = None,
    ) -> None:
        from dataclasses import replace

        from factorgraph_nl.controller import Controller, ControllerConfig
        from factorgraph_nl.grounding import check_something_to_ground
        from factorgraph_nl.language.parser import parse_command
        from factorgraph_nl.planning import check_backend

        if not str(command).strip():
            raise FgnlError("empty command", fix="send a command in words, e.g. 'Go to the lab.'")
        parsed = parse_command(str(command))
        check_something_to_ground(parsed.sdcs)
        self.scene = LiveScene(robot, people, dt=dt, max_time=max_time)
        # Every landmark phrase must match something now: an unknown one is bad input.
        _check_phrases(parsed, world, robot, people or {}, speaker)
        config = ControllerConfig()
        if backend is not None:
            config = replace(config, backend=check_backend(backend))
        self.command = parsed.command
        self.sdcs = [s.to_json() for s in parsed.sdcs]
        self.controller = Controller(
            parsed.sdcs, world, self.scene, config, command=parsed.command, speaker=speaker
        )
        self._route: Any = None

    @property
    def status(self) -> str:
        """``running`` until the controller ends the run: then its status.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> LiveRun(load_world("willow"), "Go to the kitchen.", robot=(30.0, 50.0)).status
        'running'
        """
        outcome = self.controller.outcome
        return "running" if outcome is None else outcome.status

    @property
    def reason(self) -> str:
        """Why the run ended (empty while it runs).

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> LiveRun(load_world("willow"), "Go to the kitchen.", robot=(30.0, 50.0)).reason
        ''
        """
        outcome = self.controller.outcome
        return "" if outcome is None else outcome.reason

    def tick(self, robot: tuple[float, float], people: Mapping[str, tuple[float, float]]) -> Update:
        """Observe, let the controller re-plan when due, and return the route to drive.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> run = LiveRun(load_world("willow"), "Go to the kitchen.", robot=(30.0, 50.0))
        >>> first, second = run.tick((30.0, 50.0), {}), run.tick((30.1, 50.0), {})
        >>> first.new_plan, second.new_plan, second.route is first.route
        (True, False, True)
        """
        if self.status != "running":
            return Update(self._route, False)
        self.scene.observe(robot, people)
        self.controller.tick()
        route = self.scene.route
        new = isinstance(route, np.ndarray) and route is not self._route
        self._route = route
        return Update(route, bool(new))

    def groundings(self) -> dict[int, dict[str, str]]:
        """Each SDC's grounded landmark so far: index -> ``{"kind", "name"}``.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> run = LiveRun(load_world("willow"), "Go to the kitchen.", robot=(30.0, 50.0))
        >>> _ = run.tick((30.0, 50.0), {})
        >>> run.groundings()
        {0: {'kind': 'place', 'name': 'kitchen'}}
        """
        return {
            int(k): {"kind": g["kind"], "name": g["name"]}
            for k, g in sorted(self.controller.groundings.items())
        }

    @property
    def active_sdc(self) -> int:
        """The clause being carried out.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> LiveRun(load_world("willow"), "Go to the kitchen.", robot=(30.0, 50.0)).active_sdc
        0
        """
        return int(self.controller.active)
