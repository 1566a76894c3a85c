"""The controller on live observations: what the ROS node runs, with no ROS in it.

:class:`LiveRun` is the node's one way into the core. It parses a command (a bad one raises
the same one-line :class:`~factorgraph_nl.errors.FgnlError` as ``fgnl run``), and then, on
every tick, hands the controller the latest observation (the robot's position and the
people's) as an :class:`~factorgraph_nl.control.observations.Observation` and gets back the
route to drive: the simulator's own loop (:func:`factorgraph_nl.sim.closed_loop.run_closed_loop`),
with a robot in place of the simulation. The robot is not moved here: the route goes out as
a plan and a goal, and the next observation says where the robot got to.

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

__all__ = ["LiveRun", "Update"]

#: A person not seen for this long (s) is taken as gone; until then, as where last seen.
FORGET_AFTER = 2.0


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
    from factorgraph_nl.sim.first_step import scenario_graph

    seen = SimpleNamespace(
        robot_at=robot,
        people=[
            SimpleNamespace(name=n, at=xy, speaker=n == speaker, description=())
            for n, xy in people.items()
        ],
        speaker=speaker,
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

        from factorgraph_nl.control import Controller, ControllerConfig
        from factorgraph_nl.control.planning import check_backend
        from factorgraph_nl.graph.structure import check_something_to_ground
        from factorgraph_nl.language.parser import parse_command

        if not str(command).strip():
            raise FgnlError("empty command", fix="send a command in words, e.g. 'Go to the lab.'")
        parsed = parse_command(str(command))
        check_something_to_ground(parsed.sdcs)
        # Every landmark phrase must match something now: an unknown one is bad input.
        _check_phrases(parsed, world, robot, people or {}, speaker)
        config = ControllerConfig()
        if backend is not None:
            config = replace(config, backend=check_backend(backend))
        self.command = parsed.command
        self.sdcs = [s.to_json() for s in parsed.sdcs]
        self.dt, self.max_time = float(dt), float(max_time)
        self.controller = Controller(
            parsed.sdcs, world, config, dt=self.dt, command=parsed.command, speaker=speaker
        )
        self.steps = 0
        self._last_seen: dict[str, tuple[int, tuple[float, float]]] = {}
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
        observation = self._observation(robot, people)
        action = self.controller.tick(observation, time_up=observation.t >= self.max_time)
        self.steps += 1
        route = action.route if action is not None else self._route
        new = isinstance(route, np.ndarray) and route is not self._route
        self._route = route
        return Update(route, bool(new))

    def skip(self, robot: tuple[float, float], people: Mapping[str, tuple[float, float]]) -> None:
        """Record a tick that came too late to plan in (a re-plan ran long), so that the
        history keeps one row per tick of time.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> run = LiveRun(load_world("willow"), "Go to the kitchen.", robot=(30.0, 50.0))
        >>> _ = run.tick((30.0, 50.0), {})
        >>> run.skip((30.1, 50.0), {})
        >>> run.steps, run.controller.log.step_count
        (2, 1)
        """
        self.controller.log.record(self._observation(robot, people))
        self.steps += 1

    def _observation(
        self, robot: tuple[float, float], people: Mapping[str, tuple[float, float]]
    ) -> Any:
        from factorgraph_nl.control.observations import Observation

        for name, xy in people.items():
            self._last_seen[name] = (self.steps, (float(xy[0]), float(xy[1])))
        seen: dict[str, tuple[float, float] | None] = {}
        for name, (step, xy) in self._last_seen.items():
            recent = (self.steps - step) * self.dt <= FORGET_AFTER
            seen[name] = xy if recent else None
        t = round(self.steps * self.dt, 9)
        return Observation(t, (float(robot[0]), float(robot[1])), seen)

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
