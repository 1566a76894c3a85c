"""Simulated people: a disc of radius 0.25 m walking the roadmap under one behaviour.

Behaviours (a scenario's ``behavior: {kind: ...}``, docs/formats.md):

- ``stay``: stands still (done at once).
- ``walk_to``: waits ``delay`` s, then walks to ``goal`` at ``speed``; done on arrival.
- ``waypoints``: walks through the ``via`` points in order; done after the last.
- ``wander``: walks to a random roadmap node, then another, for ever (seeded).
- ``approach_robot``: walks towards the robot, re-routing every second, and stands still
  while within 1 m of it.
- ``follow_robot``: walks the robot's own track (its "breadcrumbs") and stops 1 m behind
  the robot measured along that track; it walks at up to the robot's top speed, 1.2 m/s,
  unless ``speed`` says otherwise, so that it can keep up.
- ``when_reached: follow_robot`` on any behaviour switches to following once the robot has
  come within 1.5 m (this is how a person is "brought").
- ``vanish_at: t`` (on the person) makes them disappear at time t: they are then absent
  from the trace, and the judge treats them as infinitely far away.

People walk the roadmap's collision-free routes; each step's stretch is also checked
against the map's free cells. A goal that cannot be routed to, or a blocked step, leaves the
person where they are with ``blocked`` set and (for walk_to / waypoints) ``done`` set, so a
run never hangs on an unreachable goal.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from factorgraph_nl.sim.geometry import advance, polyline_length, samples_along
from factorgraph_nl.sim.robot import ROBOT_TOP_SPEED

__all__ = [
    "BEHAVIOR_KINDS",
    "DEFAULT_PERSON_SPEED",
    "FOLLOW_GAP",
    "PERSON_RADIUS",
    "REACHED_DISTANCE",
    "BehaviorSpec",
    "Navigator",
    "Person",
]

#: Every behaviour kind a scenario may name.
BEHAVIOR_KINDS: tuple[str, ...] = (
    "stay",
    "walk_to",
    "waypoints",
    "wander",
    "approach_robot",
    "follow_robot",
)
PERSON_RADIUS = 0.25  # m
DEFAULT_PERSON_SPEED = 0.8  # m/s
FOLLOW_GAP = 1.0  # m behind the robot, along its track
REACHED_DISTANCE = 1.5  # m: when_reached switches to following within this of the robot
APPROACH_STOP = 1.0  # m: approach_robot stands still this close to the robot
_REPLAN_PERIOD = 1.0  # s between approach_robot re-routes
_CRUMB_SPACING = 0.05  # m between the breadcrumbs follow_robot keeps
_CHECK_SPACING = 0.05  # m between collision checks along a step


@dataclass(frozen=True)
class BehaviorSpec:
    """A behaviour as a scenario states it; goals are place names or (x, y).

    Examples
    --------
    >>> BehaviorSpec("walk_to", goal="kitchen", speed=0.8).delay
    0.0
    """

    kind: str
    goal: str | tuple[float, float] | None = None
    via: tuple[str | tuple[float, float], ...] = ()
    speed: float | None = None
    delay: float = 0.0
    when_reached: str | None = None


@dataclass(frozen=True)
class Navigator:
    """How people find their way: a router, a free-space test and the roadmap's nodes.

    Examples
    --------
    >>> nav = Navigator.open_floor()
    >>> nav.route(np.zeros(2), np.ones(2)).tolist()
    [[0.0, 0.0], [1.0, 1.0]]
    """

    route: Callable[[np.ndarray, np.ndarray], np.ndarray]
    is_free: Callable[[np.ndarray], np.ndarray]
    nodes: np.ndarray = field(default_factory=lambda: np.zeros((1, 2)))

    @classmethod
    def from_roadmap(cls, roadmap: object) -> Navigator:
        """Routes from ``roadmap.route``, wander goals its nodes; free space is the map's free
        cells plus the roadmap's inflated free space (which may count small specks of
        unknown cells inside rooms as floor), so every roadmap route is walkable.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> nav = Navigator.from_roadmap(load_world("willow").roadmap)
        >>> bool(nav.is_free(nav.nodes[:1])[0])
        True
        """
        map_free, road_free = roadmap.map.is_free, roadmap.is_free  # type: ignore[attr-defined]
        return cls(
            route=roadmap.route,  # type: ignore[attr-defined]
            is_free=lambda points: map_free(points) | road_free(points),
            nodes=np.asarray(roadmap.nodes_xy(), dtype=float),  # type: ignore[attr-defined]
        )

    @classmethod
    def open_floor(cls, nodes: np.ndarray | None = None) -> Navigator:
        """Straight-line routes on an obstacle-free floor (for tests and examples).

        Examples
        --------
        >>> Navigator.open_floor().is_free(np.zeros((2, 2))).tolist()
        [True, True]
        """
        return cls(
            route=lambda a, b: np.vstack([a, b]).astype(float),
            is_free=lambda p: np.ones(len(np.asarray(p).reshape(-1, 2)), dtype=bool),
            nodes=np.zeros((1, 2)) if nodes is None else np.asarray(nodes, dtype=float),
        )

    def random_goal(self, rng: np.random.Generator) -> np.ndarray:
        """A roadmap node drawn with ``rng``.

        Examples
        --------
        >>> nav = Navigator.open_floor(nodes=np.array([[1.0, 1.0], [2.0, 2.0]]))
        >>> nav.random_goal(np.random.default_rng(0)).tolist() in ([1.0, 1.0], [2.0, 2.0])
        True
        """
        return self.nodes[int(rng.integers(len(self.nodes)))].copy()


class Person:
    """One simulated person: position, heading, current behaviour and flags.

    Parameters
    ----------
    name : str
    xy : (2,) array-like
    behavior : BehaviorSpec
    navigator : Navigator
    goals : sequence of (2,) arrays
        The behaviour's goal (walk_to) or via points (waypoints), resolved to metres.
    vanish_at : float, optional
        Time (s) at which the person disappears.

    Examples
    --------
    >>> person = Person("bob", (0.0, 0.0), BehaviorSpec("walk_to", speed=1.0),
    ...                 Navigator.open_floor(), goals=[np.array([2.0, 0.0])])
    >>> rng = np.random.default_rng(0)
    >>> for _ in range(3):
    ...     person.step(1.0, np.array([9.0, 9.0]), rng)
    >>> person.xy.tolist(), person.done, person.kind
    ([2.0, 0.0], True, 'walk_to')
    """

    def __init__(
        self,
        name: str,
        xy: np.ndarray | tuple[float, float],
        behavior: BehaviorSpec,
        navigator: Navigator,
        *,
        goals: tuple[np.ndarray, ...] | list[np.ndarray] = (),
        speaker: bool = False,
        vanish_at: float | None = None,
    ) -> None:
        self.name = name
        self.xy = np.asarray(xy, dtype=float).reshape(2).copy()
        self.heading = 0.0
        self.behavior = behavior
        self.kind = behavior.kind
        self.navigator = navigator
        self.goals = [np.asarray(g, dtype=float).reshape(2) for g in goals]
        self.speaker = speaker
        self.vanish_at = vanish_at
        self.time = 0.0
        self.present = True
        self.done = self.kind == "stay"
        self.blocked = False
        self.note = ""  # why the person is blocked
        self.speed = behavior.speed if behavior.speed is not None else DEFAULT_PERSON_SPEED
        self._route: np.ndarray | None = None
        self._routed_at = -np.inf
        self._crumbs: list[np.ndarray] = []
        if self.kind == "follow_robot" and behavior.speed is None:
            self.speed = ROBOT_TOP_SPEED

    # -- helpers -------------------------------------------------------------------------
    def _plan(self, goal: np.ndarray) -> bool:
        try:
            route = np.asarray(self.navigator.route(self.xy, goal), dtype=float).reshape(-1, 2)
        except Exception as err:  # any routing failure means the goal is unreachable
            self._stuck(f"no route to {np.round(goal, 2).tolist()}: {err}")
            return False
        self._route = np.vstack([self.xy, route])
        return True

    def _stuck(self, note: str) -> None:
        self.blocked, self.note, self._route = True, note, None
        if self.kind in ("walk_to", "waypoints"):
            self.done = True

    def _walk(self, path: np.ndarray, distance: float) -> np.ndarray | None:
        """Move up to ``distance`` along ``path`` (from self.xy); return the rest, or None."""
        here, rest = advance(path, distance)
        stretch = np.vstack([path[: len(path) - len(rest) + 1], here])
        checks = samples_along(stretch, _CHECK_SPACING)[1:]
        if len(checks) and not bool(np.all(self.navigator.is_free(checks))):
            return None
        if np.linalg.norm(here - self.xy) > 1e-9:
            self.heading = float(np.arctan2(here[1] - self.xy[1], here[0] - self.xy[0]))
        self.xy = here
        return rest

    def _follow_route(self, dt: float) -> bool:
        """Advance along the current route; True when it is finished."""
        assert self._route is not None
        rest = self._walk(self._route, self.speed * dt)
        if rest is None:
            self._stuck("the way ahead is blocked")
            return False
        self._route = rest
        return polyline_length(rest) < 1e-9

    # -- behaviours ----------------------------------------------------------------------
    def _step_goals(self, dt: float) -> None:
        if self.time < self.behavior.delay or self.done:
            return
        if self._route is None and (not self.goals or not self._plan(self.goals[0])):
            self.done = self.done or not self.goals
            return
        if self._follow_route(dt):
            self.goals.pop(0)
            self._route = None
            self.done = not self.goals

    def _step_wander(self, dt: float, rng: np.random.Generator) -> None:
        if self._route is None and not self._plan(self.navigator.random_goal(rng)):
            self.blocked = False  # an unreachable node: draw another next step
            return
        if self._follow_route(dt):
            self._route = None

    def _step_approach(self, dt: float, robot_xy: np.ndarray) -> None:
        if np.linalg.norm(robot_xy - self.xy) <= APPROACH_STOP:
            return
        if self._route is None or self.time - self._routed_at >= _REPLAN_PERIOD:
            self._routed_at = self.time
            if not self._plan(robot_xy):
                return
        self.blocked = False
        gap = polyline_length(self._route) - APPROACH_STOP
        rest = self._walk(self._route, min(self.speed * dt, max(gap, 0.0)))
        if rest is None:
            self._stuck("the way to the robot is blocked")
        else:
            self._route = rest

    def _step_follow(self, dt: float, robot_xy: np.ndarray) -> None:
        if not self._crumbs or np.linalg.norm(robot_xy - self._crumbs[-1]) >= _CRUMB_SPACING:
            self._crumbs.append(robot_xy.copy())
        path = np.vstack([self.xy, *self._crumbs])
        budget = min(self.speed * dt, max(polyline_length(path) - FOLLOW_GAP, 0.0))
        if np.linalg.norm(robot_xy - self.xy) <= FOLLOW_GAP:
            budget = 0.0  # the robot came back towards us: do not walk into it
        rest = self._walk(path, budget)
        if rest is None:  # the straight join to the track is blocked: take the roadmap
            try:
                detour = np.asarray(self.navigator.route(self.xy, robot_xy), dtype=float)
            except Exception:
                detour = None
            rest = None if detour is None else self._walk(np.vstack([self.xy, detour]), budget)
            if rest is None:
                self.blocked, self.note = True, "cannot reach the robot's track"
                return
            self._crumbs = [robot_xy.copy()]
            self.blocked = False
            return
        self.blocked = False
        self._crumbs = [p for p in rest[1:]] or [robot_xy.copy()]

    def step(self, dt: float, robot_xy: np.ndarray, rng: np.random.Generator) -> None:
        """Advance the person by ``dt`` seconds, seeing the robot at ``robot_xy``.

        Examples
        --------
        >>> bob = Person("bob", (0.0, 0.0), BehaviorSpec("stay", when_reached="follow_robot"),
        ...              Navigator.open_floor())
        >>> bob.step(0.1, np.array([1.0, 0.0]), np.random.default_rng(0))
        >>> bob.kind
        'follow_robot'
        """
        robot_xy = np.asarray(robot_xy, dtype=float).reshape(2)
        self.time = round(self.time + dt, 9)  # no drift: 10 x 0.1 s is 1.0 s
        if not self.present:
            return
        if self.vanish_at is not None and self.time >= self.vanish_at:
            self.present = False
            return
        if (
            self.behavior.when_reached == "follow_robot"
            and self.kind != "follow_robot"
            and np.linalg.norm(robot_xy - self.xy) <= REACHED_DISTANCE
        ):
            self.kind, self.done, self.blocked, self._route = "follow_robot", False, False, None
            self.speed = max(self.speed, ROBOT_TOP_SPEED)
        if self.kind in ("walk_to", "waypoints"):
            self._step_goals(dt)
        elif self.kind == "wander":
            self._step_wander(dt, rng)
        elif self.kind == "approach_robot":
            self._step_approach(dt, robot_xy)
        elif self.kind == "follow_robot":
            self._step_follow(dt, robot_xy)
