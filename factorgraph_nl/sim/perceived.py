"""The simulation as the robot perceives it: what a controller should be handed when the
scenario has ``perception:``.

:class:`PerceivedSimulation` wraps a :class:`~factorgraph_nl.sim.simulation.Simulation` and
answers a controller's questions about people from the robot's observations only:
``people_history()`` and ``person_history(name)`` are the seen tracks (the measured
positions, NaN where the robot did not see them), and ``people[name]`` is a
:class:`SeenPerson` at the last position seen, present once seen. Everything else (the
robot, time, ``step``) is the simulation's own, and the trace still comes from the
simulation itself (ground truth, with ``seen``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["PerceivedSimulation", "SeenPerson"]


@dataclass(frozen=True)
class SeenPerson:
    """A person as the robot knows them: the last position seen (NaN before any sighting).

    Examples
    --------
    >>> SeenPerson("bob", np.array([1.0, 2.0]), present=True).xy.tolist()
    [1.0, 2.0]
    """

    name: str
    xy: np.ndarray
    present: bool


class PerceivedSimulation:
    """A view of ``sim`` that shows people only as the robot's perception saw them.

    Examples
    --------
    >>> from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
    >>> from factorgraph_nl.sim.perception import Perception, PerceptionSpec
    >>> from factorgraph_nl.sim.robot import Robot
    >>> from factorgraph_nl.sim.simulation import Simulation
    >>> bob = Person("bob", (11.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor())
    >>> sensor = Perception(PerceptionSpec(range=10.0, noise=0.0), None, dt=0.5)
    >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), [bob], dt=0.5,
    ...                  perception=sensor)
    >>> view = PerceivedSimulation(sim)
    >>> view.people["bob"].present                    # 11 m away: not seen yet
    False
    >>> for _ in range(2):
    ...     _ = view.step(robot_route=(10.0, 0.0))
    >>> view.people["bob"].xy.tolist(), view.person_history("bob")[:, 0].tolist()
    ([11.0, 0.0], [nan, nan, 11.0])
    >>> view.time, view.robot.xy.tolist()             # the rest is the simulation's
    (1.0, [1.2, 0.0])
    """

    def __init__(self, sim: Any) -> None:
        self._sim = sim

    def __getattr__(self, name: str) -> Any:
        return getattr(self._sim, name)

    @property
    def simulation(self) -> Any:
        """The simulation behind the view (ground truth).

        Examples
        --------
        >>> from factorgraph_nl.sim.robot import Robot
        >>> from factorgraph_nl.sim.simulation import Simulation
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)))
        >>> PerceivedSimulation(sim).simulation is sim
        True
        """
        return self._sim

    def people_history(self) -> dict[str, np.ndarray]:
        """Every person's seen track, (T, 2), NaN where not seen.

        Examples
        --------
        >>> from factorgraph_nl.sim.robot import Robot
        >>> from factorgraph_nl.sim.simulation import Simulation
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)))
        >>> PerceivedSimulation(sim).people_history()
        {}
        """
        return self._sim.tracks()

    def person_history(self, name: str) -> np.ndarray:
        """One person's seen track (see :meth:`people_history`).

        Examples
        --------
        >>> from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
        >>> from factorgraph_nl.sim.robot import Robot
        >>> from factorgraph_nl.sim.simulation import Simulation
        >>> bob = Person("bob", (1.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor())
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), [bob])
        >>> PerceivedSimulation(sim).person_history("bob").tolist()   # no sensor: the truth
        [[1.0, 0.0]]
        """
        return self._sim.tracks()[name]

    @property
    def people(self) -> dict[str, SeenPerson]:
        """Each person at the last position seen; ``present`` once they have been seen.

        Examples
        --------
        >>> from factorgraph_nl.sim.robot import Robot
        >>> from factorgraph_nl.sim.simulation import Simulation
        >>> PerceivedSimulation(Simulation(Robot((0.0, 0.0), lambda p: p[:, 0] > -1))).people
        {}
        """
        out = {}
        for name, track in self._sim.tracks().items():
            seen = np.flatnonzero(~np.isnan(track[:, 0]))
            xy = track[seen[-1]].copy() if len(seen) else np.full(2, np.nan)
            out[name] = SeenPerson(name, xy, present=bool(len(seen)))
        return out
