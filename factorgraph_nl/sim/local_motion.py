"""How simulated people steer: reciprocal collision avoidance (ORCA) round people, robot, walls.

Each step every person says where they would like to be (their behaviour's next point
along their route, :meth:`~factorgraph_nl.sim.people.Person.intend`); that becomes a
preferred velocity, and ORCA (the RVO2 library through :mod:`pyrvo`) picks for each person
the velocity nearest to it that keeps clear of the others, of the robot and of the walls
(:mod:`factorgraph_nl.sim.walls`) for the next ``time_horizon`` seconds. People therefore
slow down, side-step and pass each other as people do, and a person walking at a standing
robot walks round it.

The robot is an agent the people see but do not control: it is placed where it drove, with
the velocity it drove at, before the people's step, and what ORCA would have it do is
ignored. ORCA assumes that everyone takes half the effort of avoiding a collision; the robot
takes none, so the people keep a wider berth from it (``robot_margin``) to stay clear of it
on their own.

ORCA runs in single precision; with the same inputs it gives the same outputs, so a
scenario's run stays deterministic. Building the walls' search tree takes a second or two
on a large office map, so obstacle-loaded simulators are pooled per map and reused by later
runs in the same process. They are not emptied with pyrvo's ``clear_agents`` (in 0.4.3 its
agent search tree keeps pointers to the deleted agents, and runs stop being reproducible);
instead a reused simulator's agents are parked far away and taken over one by one, every
setting and the velocity set afresh, as a new agent would have them.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["LocalMotion", "Steering", "side_step"]

_FAR = 1.0e5  # m: where absent agents are parked, out of everyone's way
# pooled simulators: id(walls) -> (the walls object, dt -> simulators not in use)
_POOL: dict[int, tuple[Any, dict[float, list[Any]]]] = {}


@dataclass(frozen=True)
class Steering:
    """How people steer (ORCA's parameters; lengths in m, times in s).

    Parameters
    ----------
    neighbor_distance : float
        People heed others within this distance.
    max_neighbors : int
        ... and at most this many of them.
    time_horizon : float
        How far ahead a walking person keeps clear of other people and the robot.
    time_horizon_standing : float
        How far ahead a person standing still does: they step aside only for someone about
        to walk into them, and do not back away from everyone who comes near.
    time_horizon_walls : float
        How far ahead a person keeps clear of walls.
    person_margin : float
        Added to a person's radius for steering, so that bodies do not touch.
    robot_margin : float
        Added to the robot's radius for steering (the robot does not help avoid them).
    look_ahead : float
        How far ahead a walker looks for someone standing in their way (see
        :func:`side_step`).
    passing_gap : float
        The gap a walker leaves when passing someone who stands in their way.

    Examples
    --------
    >>> Steering().time_horizon
    2.0
    """

    neighbor_distance: float = 4.0
    max_neighbors: int = 10
    time_horizon: float = 2.0
    time_horizon_standing: float = 0.5
    time_horizon_walls: float = 0.6
    person_margin: float = 0.03
    robot_margin: float = 0.15
    look_ahead: float = 3.0
    passing_gap: float = 0.15


def side_step(
    xy: np.ndarray,
    velocity: np.ndarray,
    standing: np.ndarray,
    reach: np.ndarray,
    look_ahead: float,
    side: dict[int, float] | None = None,
) -> tuple[np.ndarray, int, float]:
    """Turn a walker's preferred velocity to pass someone who stands in the way.

    ORCA alone lets a walker who heads straight at someone standing still (who does not
    step aside, like the robot) slow down and stop in front of them: the velocities it may
    choose are all on the far side of a line square to the walker's heading. A person would
    aim past them instead; so does this. Of the discs (centres ``standing``, radii
    ``reach``: both bodies and a gap) that the straight line ahead crosses within
    ``look_ahead`` m, the nearest is passed along the tangent to it, on the side away from
    the walker's line (on the walker's right when it is dead ahead), or on the side
    ``side[index]`` (+1 left, -1 right) chosen before, so that a walker does not waver.

    Returns the new velocity, the index of the disc passed (-1: none) and the side.

    Examples
    --------
    >>> v, index, side = side_step(np.zeros(2), np.array([1.0, 0.0]), np.array([[2.0, 0.0]]),
    ...                            np.array([1.0]), 3.0)
    >>> v.round(3).tolist(), index, side                     # passes on the right
    ([0.866, -0.5], 0, -1.0)
    >>> side_step(np.zeros(2), np.array([1.0, 0.0]), np.array([[2.0, 1.5]]),
    ...           np.array([1.0]), 3.0)[0].tolist()          # not in the way
    [1.0, 0.0]
    """
    speed = float(np.linalg.norm(velocity))
    if speed < 1e-9 or len(standing) == 0:
        return velocity, -1, 0.0
    heading = velocity / speed
    offset = np.asarray(standing, dtype=float).reshape(-1, 2) - xy
    along = offset @ heading
    across = heading[0] * offset[:, 1] - heading[1] * offset[:, 0]  # > 0: on the left
    distance = np.hypot(offset[:, 0], offset[:, 1])
    blocking = (along > 0) & (along < look_ahead) & (np.abs(across) < reach) & (distance > reach)
    if not blocking.any():
        return velocity, -1, 0.0
    nearest = int(np.flatnonzero(blocking)[np.argmin(distance[blocking])])
    turn = np.arcsin(min(1.0, reach[nearest] / distance[nearest]))
    chosen = (side or {}).get(nearest)
    if chosen is None:
        # away from the disc; one dead ahead (or to the left) is passed on the right
        chosen = -1.0 if across[nearest] >= -1e-3 else 1.0
    angle = np.arctan2(offset[nearest, 1], offset[nearest, 0]) + chosen * turn
    return speed * np.array([np.cos(angle), np.sin(angle)]), nearest, chosen


def _build(walls: tuple[np.ndarray, ...], dt: float) -> Any:
    import pyrvo

    simulator = pyrvo.RVOSimulator()
    simulator.set_time_step(float(dt))
    for polygon in walls:
        simulator.add_obstacle([(float(x), float(y)) for x, y in polygon])
    simulator.process_obstacles()
    return simulator


class LocalMotion:
    """An ORCA simulator for one run: people and the robot as discs among the walls.

    Parameters
    ----------
    walls : sequence of (K, 2) arrays
        Obstacle outlines in ORCA's winding (see :func:`~factorgraph_nl.sim.walls.wall_polygons`).
    dt : float
        The simulation step (s).
    steering : Steering, optional
    pooled : bool
        Reuse (and return, when this object is dropped) a simulator already loaded with the
        very same ``walls`` object: pass the cached tuple of
        :func:`~factorgraph_nl.sim.walls.wall_polygons`.

    Examples
    --------
    >>> motion = LocalMotion([], dt=0.1)
    >>> a = motion.add_person((0.0, 0.0), radius=0.25, max_speed=1.0)
    >>> b = motion.add_person((4.0, 0.0), radius=0.25, max_speed=1.0)
    >>> for _ in range(60):           # two people walk head on at each other ...
    ...     motion.prefer(a, (1.0, 0.0)); motion.prefer(b, (-1.0, 0.0))
    ...     motion.advance()
    >>> x_a, y_a = motion.position(a); x_b, y_b = motion.position(b)
    >>> bool(x_a > 3.0 and x_b < 1.0), bool(abs(y_a - y_b) > 0.5)   # ... and pass each other
    (True, True)
    """

    def __init__(
        self,
        walls: Any = (),
        *,
        dt: float,
        steering: Steering | None = None,
        pooled: bool = False,
    ) -> None:
        self.steering = Steering() if steering is None else steering
        self.dt = float(dt)
        spare: list[Any] = []
        if pooled:
            entry = _POOL.get(id(walls))
            if entry is None or entry[0] is not walls:
                entry = _POOL[id(walls)] = (walls, {})
            spare = entry[1].setdefault(self.dt, [])
        self._used = 0  # agents of this run; any beyond are parked, left from earlier runs
        if spare:
            self._sim = spare.pop()
            for index in range(self._sim.get_num_agents()):
                self._park(index)
        else:
            self._sim = _build(tuple(np.asarray(w, dtype=float) for w in walls), self.dt)
        if pooled:
            weakref.finalize(self, spare.append, self._sim)
        self._robot: int | None = None

    def _park(self, index: int) -> None:
        self.place(index, None)
        self._sim.set_agent_max_speed(index, 0.0)

    def _add(self, xy: Any, radius: float, max_speed: float, horizon: float) -> int:
        s = self.steering
        x, y = (float(v) for v in np.asarray(xy, dtype=float).reshape(2))
        index = self._used
        self._used += 1
        if index >= self._sim.get_num_agents():
            return int(
                self._sim.add_agent(
                    (x, y),
                    s.neighbor_distance,
                    s.max_neighbors,
                    horizon,
                    s.time_horizon_walls,
                    float(radius),
                    float(max_speed),
                )
            )
        sim = self._sim  # take over a parked agent, as add_agent would set it up
        sim.set_agent_neighbor_dist(index, s.neighbor_distance)
        sim.set_agent_max_neighbors(index, s.max_neighbors)
        sim.set_agent_time_horizon(index, horizon)
        sim.set_agent_time_horizon_obst(index, s.time_horizon_walls)
        sim.set_agent_radius(index, float(radius))
        sim.set_agent_max_speed(index, float(max_speed))
        self.place(index, (x, y))
        return index

    def add_person(self, xy: Any, *, radius: float, max_speed: float) -> int:
        """Add a person (a disc of ``radius`` m walking at up to ``max_speed`` m/s); its index.

        Examples
        --------
        >>> LocalMotion([], dt=0.1).add_person((1.0, 2.0), radius=0.25, max_speed=0.8)
        0
        """
        return self._add(
            xy, radius + self.steering.person_margin, max_speed, self.steering.time_horizon
        )

    def add_robot(self, xy: Any, *, radius: float) -> int:
        """Add the robot (placed by :meth:`place`, never steered); its index.

        Examples
        --------
        >>> motion = LocalMotion([], dt=0.1)
        >>> motion.add_robot((0.0, 0.0), radius=0.3), motion.robot
        (0, 0)
        """
        self._robot = self._add(xy, radius + self.steering.robot_margin, 0.0, 0.1)
        return self._robot

    @property
    def robot(self) -> int | None:
        """The robot's index, if it was added.

        Examples
        --------
        >>> LocalMotion([], dt=0.1).robot is None
        True
        """
        return self._robot

    def place(self, index: int, xy: Any, velocity: Any = (0.0, 0.0)) -> None:
        """Put agent ``index`` at ``xy`` moving at ``velocity`` (``None``: park it far away).

        Examples
        --------
        >>> motion = LocalMotion([], dt=0.1)
        >>> i = motion.add_person((0.0, 0.0), radius=0.25, max_speed=1.0)
        >>> motion.place(i, (3.0, 4.0)); motion.position(i).tolist()
        [3.0, 4.0]
        """
        if xy is None:
            xy = (_FAR + 10.0 * index, _FAR)
        x, y = (float(v) for v in np.asarray(xy, dtype=float).reshape(2))
        vx, vy = (float(v) for v in np.asarray(velocity, dtype=float).reshape(2))
        self._sim.set_agent_position(index, (x, y))
        self._sim.set_agent_velocity(index, (vx, vy))
        self._sim.set_agent_pref_velocity(index, (vx, vy))

    def prefer(
        self,
        index: int,
        velocity: Any,
        max_speed: float | None = None,
        time_horizon: float | None = None,
    ) -> None:
        """Set the velocity agent ``index`` would like to walk at (and its top speed and
        time horizon, if given).

        Examples
        --------
        >>> motion = LocalMotion([], dt=0.5)
        >>> i = motion.add_person((0.0, 0.0), radius=0.25, max_speed=1.0)
        >>> motion.prefer(i, (2.0, 0.0), max_speed=2.0); motion.advance()
        >>> motion.position(i).tolist()
        [1.0, 0.0]
        """
        vx, vy = (float(v) for v in np.asarray(velocity, dtype=float).reshape(2))
        self._sim.set_agent_pref_velocity(index, (vx, vy))
        if max_speed is not None:
            self._sim.set_agent_max_speed(index, float(max_speed))
        if time_horizon is not None:
            self._sim.set_agent_time_horizon(index, float(time_horizon))

    def advance(self) -> None:
        """One ORCA step of ``dt``: every agent moves (the robot's move is undone).

        Examples
        --------
        >>> motion = LocalMotion([], dt=0.1)
        >>> r = motion.add_robot((0.0, 0.0), radius=0.3)
        >>> motion.place(r, (1.0, 0.0), velocity=(1.0, 0.0)); motion.advance()
        >>> motion.position(r).tolist()
        [1.0, 0.0]
        """
        robot = None
        if self._robot is not None:
            robot = (
                self._sim.get_agent_position(self._robot).to_tuple(),
                self._sim.get_agent_velocity(self._robot).to_tuple(),
            )
        self._sim.do_step()
        if robot is not None:
            self.place(self._robot, robot[0], robot[1])

    def position(self, index: int) -> np.ndarray:
        """Where agent ``index`` is, shape (2,), float64.

        Examples
        --------
        >>> motion = LocalMotion([], dt=0.1)
        >>> motion.position(motion.add_person((0.5, 0.25), radius=0.25, max_speed=1.0)).tolist()
        [0.5, 0.25]
        """
        return np.array(self._sim.get_agent_position(index).to_tuple(), dtype=float)
