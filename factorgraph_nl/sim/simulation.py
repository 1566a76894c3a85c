"""The stepped simulation: time, the robot, the people and the history of their positions.

A :class:`Simulation` knows nothing about planning. A controller calls :meth:`Simulation.step`
once per fixed step (``dt``, 0.1 s by default) with the route it wants the robot to drive
(re-planned, say, every second); the robot moves first, then every person reacts to the
robot's new position. The history (one row per step, starting with the initial state at
t = 0) is what the planner conditions on (the paper's H) and what the trace records.

People either walk straight to where their behaviour aims (a Simulation made directly, as
in small tests) or are steered by reciprocal collision avoidance among each other, the robot
and the walls (:mod:`factorgraph_nl.sim.local_motion`; every run of a scenario).

Randomness (``wander``) comes from one generator per person, seeded from the scenario's seed
and the person's index, so the same scenario always gives the same run.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.control.observations import Observation
from factorgraph_nl.sim.local_motion import LocalMotion
from factorgraph_nl.sim.people import PERSON_RADIUS, Navigator, Person
from factorgraph_nl.sim.perception import Perception, Sighting, sight_of
from factorgraph_nl.sim.robot import ROBOT_RADIUS, Move, Robot
from factorgraph_nl.sim.steering import steer_people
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
    local_motion : LocalMotion, optional
        Steers the people (they give way to each other and to the robot, and keep off the
        walls); without it they walk straight to where their behaviour aims.
    perception : Perception, optional
        The robot's people sensor: with it, every step records what the robot saw
        (:meth:`observations`, :meth:`tracks`, the trace's ``seen``); without it the robot
        sees everyone present, exactly.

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
        local_motion: LocalMotion | None = None,
        perception: Perception | None = None,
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
        # The histories as arrays, grown by the rows added since the last call (the
        # controller asks for them at every re-plan; rebuilding them from the lists of
        # rows cost milliseconds a re-plan in a crowd).
        self._stacked: dict[str | None, np.ndarray] = {}
        self._active = [0]
        self._costs: list[float | None] = [None]
        self._plans: list[tuple[float, np.ndarray]] = []
        self.last_move: Move | None = None
        #: People the robot sees whom no command names (a crowd's bystanders).
        self.unnamed: frozenset[str] = frozenset()
        self.local_motion = local_motion
        self.perception = perception
        self._observations: list[Sighting] = []
        self._tracks: dict[str, list[tuple[float, float]]] = {}  # what the robot saw of each
        self._agents: dict[str, int] = {}
        self._passing: dict[str, tuple[str, float]] = {}  # whom each walker passes, on which side
        self._wedged: dict[str, float] = {}  # how long each walker has been held by walls
        if local_motion is not None:
            local_motion.add_robot(robot.xy, radius=ROBOT_RADIUS)
            for name, person in self.people.items():
                person.steered = True
                self._agents[name] = local_motion.add_person(
                    person.xy, radius=PERSON_RADIUS, max_speed=person.speed
                )
        self._observe()

    @classmethod
    def from_scenario(
        cls, scenario: Scenario, world: Any = None, *, steer_people: bool = True
    ) -> Simulation:
        """Set up a scenario's robot and people in ``world`` (default: the scenario's world).

        With ``steer_people`` (the default) people are steered by local motion among the
        map's walls; without, they walk straight along their routes as scripted.

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> sim = Simulation.from_scenario(default_scenario("Go to the kitchen."))
        >>> sim.time, list(sim.people), sim.dt
        (0.0, ['person'], 0.1)
        """
        world = scenario.load_world() if world is None else world
        scenario = scenario.with_crowd(world)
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
        motion = None
        if steer_people:
            from factorgraph_nl.sim.walls import wall_polygons

            walls = wall_polygons(world.map, world.roadmap)
            motion = LocalMotion(walls, dt=scenario.limits.dt, pooled=True)
        sim = cls(
            robot,
            people,
            dt=scenario.limits.dt,
            seed=scenario.seed,
            max_time=scenario.limits.max_time,
            local_motion=motion,
            perception=None
            if scenario.perception is None
            else Perception(
                scenario.perception, sight_of(world.map), dt=scenario.limits.dt, seed=scenario.seed
            ),
        )
        # A crowd's bystanders are seen, and kept clear of, but no command names them.
        sim.unnamed = frozenset(spec.name for spec in scenario.people if spec.crowd)
        return sim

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
        before = self.robot.xy.copy()
        move = self.robot.achieve_state(robot_route, self.dt)
        if self.local_motion is None:
            for name, person in self.people.items():
                person.step(self.dt, self.robot.xy, self._rngs[name])
        else:
            steer_people(self, before)
        self.step_count += 1
        self._robot.append(self.robot.xy.copy())
        for name, person in self.people.items():
            self._people[name].append(self._seen(person))
        self._active.append(int(active_sdc))
        self._costs.append(plan_cost)
        self._observe()
        self.last_move = move
        return move

    def _record_plan(self, route: Any) -> None:
        # A route given anew (not the same array again) is a new plan: kept for the trace.
        if not isinstance(route, np.ndarray) or route.ndim != 2:
            return
        if self._plans and self._plans[-1][1] is route:
            return
        self._plans.append((self.time, route))

    def _observe(self) -> None:
        if self.perception is None:
            return
        present = {name: p.xy for name, p in self.people.items() if p.present}
        observation = self.perception.observe(self.time, self.robot.xy, present)
        self._observations.append(observation)
        for name in self.people:
            xy = observation.people.get(name)
            self._tracks.setdefault(name, []).append((np.nan, np.nan) if xy is None else xy)

    def sightings(self) -> list[Sighting] | None:
        """What the robot's perception reported at every step so far (None without it).

        Examples
        --------
        >>> Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool))).sightings() is None
        True
        """
        return None if self.perception is None else list(self._observations)

    def tracks(self) -> dict[str, np.ndarray]:
        """What the robot has seen of each person: (T, 2) like :meth:`people_history`, with
        the measured position where seen and NaN where not (ground truth without perception).

        Examples
        --------
        >>> from factorgraph_nl.sim.people import BehaviorSpec
        >>> from factorgraph_nl.sim.perception import PerceptionSpec
        >>> bob = Person("bob", (11.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor())
        >>> sensor = Perception(PerceptionSpec(range=10.0), None, dt=0.5)
        >>> sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), [bob], dt=0.5,
        ...                  perception=sensor)
        >>> _ = sim.step(robot_route=(10.0, 0.0)); _ = sim.step(robot_route=(10.0, 0.0))
        >>> np.isnan(sim.tracks()["bob"][:, 0]).tolist()     # in range from the 2nd step
        [True, True, False]
        """
        if self.perception is None:
            return self.people_history()
        return {name: np.array(track) for name, track in self._tracks.items()}

    def observe(self) -> Observation:
        """What the robot observes now: the time, its position, the people present.

        A person who is not present (vanished) is known but not seen (None). With perception
        on, people are where the robot's perception saw them, and None when it did not
        (:mod:`factorgraph_nl.sim.perception`): the controller then plans on tracks.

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
        >>> from factorgraph_nl.sim.perception import PerceptionSpec
        >>> far = Person("al", (12.0, 0.0), BehaviorSpec("stay"), Navigator.open_floor())
        >>> sensor = Perception(PerceptionSpec(range=10.0), None, dt=0.5)
        >>> free = lambda p: np.ones(len(p), bool)
        >>> Simulation(Robot((0.0, 0.0), free), [far], dt=0.5, perception=sensor).observe().people
        {'al': None}
        """
        people: dict[str, tuple[float, float] | None] = {}
        for name in self.people:
            if self.perception is not None:
                people[name] = self._observations[-1].people.get(name)
                continue
            xy = self._people[name][-1]
            people[name] = None if np.isnan(xy[0]) else (float(xy[0]), float(xy[1]))
        robot = self._robot[-1]
        blocked = self.last_move is not None and bool(self.last_move.blocked)
        unnamed = self.unnamed & people.keys()
        return Observation(
            self.time, (float(robot[0]), float(robot[1])), people, blocked, frozenset(unnamed)
        )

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

    def _history(self, key: str | None, rows: list[np.ndarray]) -> np.ndarray:
        done = self._stacked.get(key)
        if done is None or len(done) > len(rows):
            done = np.array(rows, dtype=float).reshape(-1, 2)
        elif len(done) < len(rows):
            done = np.concatenate([done, np.array(rows[len(done) :], dtype=float)])
        self._stacked[key] = done
        return done.copy()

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
        return self._history(None, self._robot)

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
        return self._history(name, self._people[name])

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
        replans: Sequence[Mapping[str, Any]] = (),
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
            seen = None if self.perception is None else self._observations[i].seen
            steps.append(
                TraceStep(
                    round(float(t), 9),
                    (float(xy[0]), float(xy[1])),
                    people,
                    self._active[i],
                    self._costs[i],
                    seen=seen,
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
            replans=tuple(replans),
        )
