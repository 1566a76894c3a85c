"""What the controller knows: observations of the robot and the people, step by step.

The controller is driven by observations, not by a simulator: at every step a driver (the
simulator in :mod:`factorgraph_nl.sim.closed_loop`, or a robot's ROS node) hands it an
:class:`Observation` — the time, the robot's position, the people it sees now — and gets
back what to drive. :class:`ObservationLog` keeps them as the history H of Alg. 2, at the
driver's fixed step: one row per step, NaN where a person was not seen.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Action", "Observation", "ObservationLog"]


@dataclass(frozen=True)
class Observation:
    """One step's observation: time, the robot's position, the people seen now.

    ``people`` maps a name to its position, or to None for a known person not seen now;
    ``blocked`` says the robot's last move was stopped by an obstacle; ``unnamed`` names the
    people the robot sees whom no command can name (a crowd's bystanders, a tracker's
    anonymous tracks): the plan keeps clear of them, but no phrase grounds to them.

    Examples
    --------
    >>> Observation(0.0, (1.0, 2.0), {"bob": (3.0, 2.0), "ann": None}).people["ann"] is None
    True
    """

    t: float
    robot: tuple[float, float]
    people: Mapping[str, tuple[float, float] | None] = field(default_factory=dict)
    blocked: bool = False
    unnamed: frozenset[str] = frozenset()


@dataclass(frozen=True)
class Action:
    """What the controller asks the robot to do until the next step.

    ``route`` is the polyline to drive (None: stand still); ``active_sdc`` and
    ``plan_cost`` say which clause it serves and what its plan costs.

    Examples
    --------
    >>> Action(None, 0, None).route is None
    True
    """

    route: np.ndarray | None
    active_sdc: int
    plan_cost: float | None


class ObservationLog:
    """Observations at a fixed step ``dt``, as arrays the planner subsamples.

    Examples
    --------
    >>> log = ObservationLog(dt=0.5)
    >>> log.record(Observation(0.0, (0.0, 0.0), {"bob": (2.0, 0.0)}))
    >>> log.record(Observation(0.5, (0.6, 0.0), {"bob": None}))
    >>> log.step_count, log.time, log.robot_xy.tolist()
    (1, 0.5, [0.6, 0.0])
    >>> log.person_history("bob").tolist(), log.sees("bob")
    ([[2.0, 0.0], [nan, nan]], False)
    """

    def __init__(self, dt: float) -> None:
        self.dt = float(dt)
        self._times: list[float] = []
        self._robot: list[np.ndarray] = []
        self._people: dict[str, list[np.ndarray]] = {}
        self.unnamed: set[str] = set()  # people seen whom no command can name

    def record(self, observation: Observation) -> None:
        """Append one step's observation (a person first seen now is NaN before).

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (0.0, 0.0)))
        >>> log.record(Observation(1.0, (1.0, 0.0), {"ann": (5.0, 5.0)}))
        >>> log.person_history("ann")[:, 0].tolist()
        [nan, 5.0]
        """
        steps = len(self._robot)
        self.unnamed |= set(observation.unnamed)
        self._times.append(float(observation.t))
        self._robot.append(np.asarray(observation.robot, dtype=float).reshape(2).copy())
        for name in observation.people:
            if name not in self._people:
                self._people[name] = [np.full(2, np.nan) for _ in range(steps)]
        for name, track in self._people.items():
            xy = observation.people.get(name)
            track.append(np.full(2, np.nan) if xy is None else np.asarray(xy, dtype=float).copy())

    @property
    def step_count(self) -> int:
        """Steps since the first observation (0 after the first one).

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (0.0, 0.0)))
        >>> log.step_count
        0
        """
        return len(self._robot) - 1

    @property
    def time(self) -> float:
        """The time of the latest observation.

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(2.5, (0.0, 0.0)))
        >>> log.time
        2.5
        """
        return self._times[-1]

    @property
    def robot_xy(self) -> np.ndarray:
        """The robot's latest position.

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (3.0, 4.0)))
        >>> log.robot_xy.tolist()
        [3.0, 4.0]
        """
        return self._robot[-1]

    @property
    def people(self) -> tuple[str, ...]:
        """Everyone observed so far, in the order first seen.

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}))
        >>> log.people
        ('bob',)
        """
        return tuple(self._people)

    def robot_history(self) -> np.ndarray:
        """The robot's positions so far, (T, 2).

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (0.0, 0.0)))
        >>> log.robot_history().shape
        (1, 2)
        """
        return np.array(self._robot)

    def person_history(self, name: str) -> np.ndarray:
        """A person's positions so far, (T, 2), NaN where they were not seen.

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}))
        >>> log.person_history("bob").tolist()
        [[1.0, 1.0]]
        """
        return np.array(self._people[name])

    def people_history(self) -> dict[str, np.ndarray]:
        """Every person's history (:meth:`person_history`), by name.

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}))
        >>> sorted(log.people_history())
        ['bob']
        """
        return {name: self.person_history(name) for name in self._people}

    def recent_tracks(self, steps: int) -> dict[str, np.ndarray]:
        """Every person's last ``steps`` positions (fewer early on), NaN where not seen.

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> for t in range(3):
        ...     log.record(Observation(float(t), (0.0, 0.0), {"bob": (float(t), 1.0)}))
        >>> log.recent_tracks(2)["bob"].tolist()
        [[1.0, 1.0], [2.0, 1.0]]
        """
        return {name: np.array(track[-steps:]) for name, track in self._people.items()}

    def sees(self, name: str) -> bool:
        """Whether ``name`` is seen in the latest observation.

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}))
        >>> log.sees("bob"), log.sees("ann")
        (True, False)
        """
        track = self._people.get(name)
        return track is not None and not np.isnan(track[-1][0])

    def person_xy(self, name: str) -> np.ndarray:
        """A person's latest position (NaN when not seen now).

        Examples
        --------
        >>> log = ObservationLog(dt=1.0)
        >>> log.record(Observation(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}))
        >>> log.person_xy("bob").tolist()
        [1.0, 1.0]
        """
        return self._people[name][-1]
