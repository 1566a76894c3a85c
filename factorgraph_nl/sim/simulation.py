"""The stepped simulation: time, the robot, the people and the history of their positions.

A :class:`Simulation` knows nothing about planning. A controller calls :meth:`Simulation.step`
once per fixed step (``dt``, 0.1 s by default) with the route it wants the robot to drive
(re-planned, say, every second); the robot moves first, then every person reacts to the
robot's new position. The history (one row per step, starting with the initial state at
t = 0) is what the planner conditions on (the paper's H) and what the trace records.

Randomness (``wander``) comes from one generator per person, seeded from the scenario's seed
and the person's index, so the same scenario always gives the same run.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.control.observations import Observation
from factorgraph_nl.sim.people import Navigator, Person
from factorgraph_nl.sim.robot import Move, Robot
from factorgraph_nl.sim.trace import Grounding, PlannedRoute, Trace, TraceStep

if TYPE_CHECKING:
    from factorgraph_nl.sim.scenario import Scenario

__all__ = ["DEFAULT_DT", "Simulation"]

#: The fixed simulation step (s): 0.12 m of robot travel at top speed, about a Willow cell.
DEFAULT_DT = 0.1


class Simulation:
    """The state of one simulated run.

    Parameters
    ----------
    robot : Robot
    people : sequence of Person
        Names must be unique.
    dt : float
        The fixed step (s).
    seed : int
        Seeds every person's generator.
    max_time : float
        Simulated seconds after which :attr:`timed_out` is true.

    Examples
    --------
    >>> free = lambda p: np.ones(len(p), dtype=bool)
    >>> from factorgraph_nl.sim.people import BehaviorSpec
    >>> bob = Person("bob", (5.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor())
    >>> sim = Simulation(Robot((0.0, 0.0), free), [bob], dt=0.5)
    >>> for _ in range(4):
    ...     _ = sim.step(robot_route=np.array([[0.0, 0.0], [10.0, 0.0]]))
    >>> sim.time, sim.robot_history()[-1].tolist(), sim.person_history("bob").shape
    (2.0, [2.4, 0.0], (5, 2))
    """

    def __init__(
        self,
        robot: Robot,
        people: Sequence[Person] = (),
        *,
        dt: float = DEFAULT_DT,
        seed: int = 0,
        max_time: float = 240.0,
    ) -> None:
        self.robot = robot
        self.people = {person.name: person for person in people}
        if len(self.people) != len(people):
            raise ValueError("people must have unique names")
        self.dt = float(dt)
        self.max_time = float(max_time)
        self.seed = int(seed)
        self._rngs = {
            person.name: np.random.default_rng([self.seed, index])
            for index, person in enumerate(people)
        }
        self.step_count = 0
        self._robot = [robot.xy.copy()]
        self._people = {name: [self._seen(p)] for name, p in self.people.items()}
        self._active = [0]
        self._costs: list[float | None] = [None]
        self._plans: list[tuple[float, np.ndarray]] = []
        self.last_move: Move | None = None

    @classmethod
    def from_scenario(cls, scenario: Scenario, world: Any = None) -> Simulation:
        """Set up a scenario's robot and people in ``world`` (default: the scenario's world).

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> sim = Simulation.from_scenario(default_scenario("Go to the kitchen."))
        >>> sim.time, list(sim.people), sim.dt
        (0.0, ['person'], 0.1)
        """
        world = scenario.load_world() if world is None else world
        robot = Robot(scenario.resolve(scenario.robot_at, world), world.roadmap.is_free)
        navigator = Navigator.from_roadmap(world.roadmap)
        people = []
        for spec in scenario.people:
            behavior = spec.behavior
            targets = (behavior.goal,) if behavior.goal is not None else behavior.via
            people.append(
                Person(
                    spec.name,
                    scenario.resolve(spec.at, world),
                    behavior,
                    navigator,
                    goals=[scenario.resolve(g, world) for g in targets],
                    speaker=spec.speaker,
                    vanish_at=spec.vanish_at,
                )
            )
        return cls(
            robot,
            people,
            dt=scenario.limits.dt,
            seed=scenario.seed,
            max_time=scenario.limits.max_time,
        )

    @property
    def time(self) -> float:
        """Simulated seconds since the start.

        Examples
        --------
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), dt=0.5,
        ...                  max_time=1.0)
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> sim.time
        0.5
        """
        return round(self.step_count * self.dt, 9)

    @property
    def timed_out(self) -> bool:
        """Whether the time limit has been reached.

        Examples
        --------
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), dt=0.5,
        ...                  max_time=1.0)
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> sim.timed_out, round(sim.step(robot_route=(3.0, 0.0)).moved, 6), sim.timed_out
        (False, 0.6, True)
        """
        return self.time >= self.max_time - 1e-9

    @staticmethod
    def _seen(person: Person) -> np.ndarray:
        return person.xy.copy() if person.present else np.full(2, np.nan)

    def step(
        self,
        dt: float | None = None,
        robot_route: np.ndarray | tuple[float, float] | None = None,
        *,
        active_sdc: int = 0,
        plan_cost: float | None = None,
    ) -> Move:
        """Advance one fixed step: the robot drives ``robot_route``, then the people move.

        ``dt`` may be omitted; if given it must equal the simulation's fixed step.
        ``active_sdc`` and ``plan_cost`` are recorded for the trace. The robot keeps
        driving a route it was given before when ``robot_route`` is the same array again.

        Examples
        --------
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), dt=0.5,
        ...                  max_time=1.0)
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> sim.step(robot_route=(3.0, 0.0), plan_cost=1.5).xy
        (1.2, 0.0)
        """
        if dt is not None and abs(dt - self.dt) > 1e-12:
            raise ValueError(f"the simulation step is fixed at {self.dt} s, not {dt}")
        self._record_plan(robot_route)
        move = self.robot.achieve_state(robot_route, self.dt)
        for name, person in self.people.items():
            person.step(self.dt, self.robot.xy, self._rngs[name])
        self.step_count += 1
        self._robot.append(self.robot.xy.copy())
        for name, person in self.people.items():
            self._people[name].append(self._seen(person))
        self._active.append(int(active_sdc))
        self._costs.append(plan_cost)
        self.last_move = move
        return move

    def _record_plan(self, route: Any) -> None:
        # A route given anew (not the same array again) is a new plan: kept for the trace.
        if not isinstance(route, np.ndarray) or route.ndim != 2:
            return
        if self._plans and self._plans[-1][1] is route:
            return
        self._plans.append((self.time, route))

    def observe(self) -> Observation:
        """What the robot observes now: the time, its position, the people present.

        A person who is not present (vanished) is known but not seen (None).

        Examples
        --------
        >>> from factorgraph_nl.sim.people import BehaviorSpec
        >>> bob = Person("bob", (2.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor(),
        ...              vanish_at=0.5)
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), [bob], dt=0.5)
        >>> sim.observe().people
        {'bob': (2.0, 0.0)}
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> sim.observe().t, sim.observe().robot, sim.observe().people
        (0.5, (0.6, 0.0), {'bob': None})
        """
        people = {}
        for name in self.people:
            xy = self._people[name][-1]
            people[name] = None if np.isnan(xy[0]) else (float(xy[0]), float(xy[1]))
        robot = self._robot[-1]
        blocked = self.last_move is not None and bool(self.last_move.blocked)
        return Observation(self.time, (float(robot[0]), float(robot[1])), people, blocked)

    def times(self) -> np.ndarray:
        """Times of the recorded states, shape (T,).

        Examples
        --------
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), dt=0.5,
        ...                  max_time=1.0)
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> sim.times().tolist()
        [0.0, 0.5]
        """
        return np.arange(len(self._robot)) * self.dt

    def robot_history(self) -> np.ndarray:
        """Robot positions so far, shape (T, 2), the first row at t = 0.

        Examples
        --------
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), dt=0.5,
        ...                  max_time=1.0)
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> sim.robot_history().tolist()
        [[0.0, 0.0], [0.6, 0.0]]
        """
        return np.array(self._robot)

    def person_history(self, name: str) -> np.ndarray:
        """A person's positions so far, shape (T, 2); NaN once they have vanished.

        Examples
        --------
        >>> from factorgraph_nl.sim.people import BehaviorSpec
        >>> bob = Person("bob", (2.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor(),
        ...              vanish_at=0.5)
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), [bob], dt=0.5)
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> sim.person_history("bob").tolist()
        [[2.0, 0.0], [nan, nan]]
        """
        return np.array(self._people[name])

    def people_history(self) -> dict[str, np.ndarray]:
        """Every person's history (see :meth:`person_history`).

        Examples
        --------
        >>> from factorgraph_nl.sim.people import BehaviorSpec
        >>> bob = Person("bob", (2.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor(),
        ...              vanish_at=0.5)
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), [bob], dt=0.5)
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> list(sim.people_history())
        ['bob']
        """
        return {name: self.person_history(name) for name in self.people}

    def to_trace(
        self,
        command: str,
        sdcs: Sequence[dict[str, Any]],
        status: str,
        *,
        map_name: str,
        groundings: Sequence[Grounding] = (),
    ) -> Trace:
        """The run so far as a :class:`~factorgraph_nl.sim.trace.Trace` (absent people omitted).

        Examples
        --------
        >>> from factorgraph_nl.sim.people import BehaviorSpec
        >>> bob = Person("bob", (2.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor(),
        ...              vanish_at=0.5)
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), [bob], dt=0.5)
        >>> _ = sim.step(robot_route=(3.0, 0.0))
        >>> trace = sim.to_trace("Go.", [], "completed", map_name="willow")
        >>> [step.people for step in trace.steps]
        [{'bob': (2.0, 0.0)}, {}]
        """
        steps = []
        for i, (t, xy) in enumerate(zip(self.times(), self._robot, strict=True)):
            people = {
                name: (float(track[i][0]), float(track[i][1]))
                for name, track in self._people.items()
                if not np.isnan(track[i][0])
            }
            steps.append(
                TraceStep(
                    round(float(t), 9),
                    (float(xy[0]), float(xy[1])),
                    people,
                    self._active[i],
                    self._costs[i],
                )
            )
        plans = tuple(PlannedRoute(t, np.array(route, dtype=float)) for t, route in self._plans)
        return Trace(
            command,
            tuple(sdcs),
            map_name,
            self.dt,
            status,
            tuple(steps),
            tuple(groundings),
            plans=plans,
        )
