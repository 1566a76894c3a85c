"""Simulated people: a disc of radius 0.25 m walking the roadmap under one behaviour.

Behaviours (a scenario's ``behavior: {kind: ...}``, docs/formats.md):

- ``stay``: stands still (done at once).
- ``walk_to``: waits ``delay`` s, then walks to ``goal`` at ``speed``; done on arrival.
- ``waypoints``: walks through the ``via`` points in order; done after the last.
- ``wander``: walks to a random roadmap node (or, given ``via``, one of those points), then
  another, for ever (seeded).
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

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from factorgraph_nl.sim.geometry import advance, polyline_length, project, samples_along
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
# Steered people (local motion) drift off their route and rejoin it:
_REJOIN_REACH = 2.0  # m of the route ahead in which the nearest point is looked for
_LOOKAHEAD = 0.5  # m: they head for the route this far beyond the nearest point on it
_OFF_ROUTE = 1.5  # m: pushed farther than this from the route, they route again
_STALL_NEAR = 1.0  # m: this close to the end of a walk ...
_STALL_SPEED = 0.1  # m/s: ... barely getting nearer it ...
_STALL_SECONDS = 2.0  # s: ... for this long (someone stands there), they count as arrived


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
        The behaviour's goal (walk_to) or via points (waypoints; wander among them),
        resolved to metres.
    vanish_at : float, optional
        Time (s) at which the person disappears.
    steered : bool
        Whether a local-motion simulator moves the person (:meth:`intend`, then
        :meth:`moved`) instead of :meth:`step` walking them straight to their aim.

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
        steered: bool = False,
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
        self.steered = steered  # moved by local motion (see :meth:`moved`)
        self.target: np.ndarray | None = None  # where the person aims this step
        self._stalled = 0.0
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

    def _reroute(self) -> None:
        """A steered person off their route takes a new one from here to where it went;
        if the roadmap cannot route from here (pushed close to a wall), they keep the old
        one and try again next time, rather than giving up on their walk."""
        assert self._route is not None
        route = self._route
        try:
            fresh = self.navigator.route(self.xy, route[-1])
        except Exception:  # no route from this spot: keep walking the old one
            return
        self._route = np.vstack([self.xy, np.asarray(fresh, dtype=float).reshape(-1, 2)])

    def _stuck(self, note: str) -> None:
        self.blocked, self.note, self._route = True, note, None
        if self.kind in ("walk_to", "waypoints"):
            self.done = True

    def _walk(self, path: np.ndarray, distance: float) -> np.ndarray | None:
        """Aim up to ``distance`` along ``path`` (from self.xy); return the rest, or None.

        The point aimed at becomes :attr:`target`; :meth:`step` walks there at once, a
        local-motion simulator steers towards it (:meth:`moved` then says where they got).
        A steered person's aim is checked against the walls by the simulation, for
        everyone at once (:meth:`aim_blocked`).
        """
        here, rest = advance(path, distance)
        if self.steered:
            self.target = here
            return rest
        stretch = np.vstack([path[: len(path) - len(rest) + 1], here])
        checks = samples_along(stretch, _CHECK_SPACING)[1:]
        if len(checks) and not bool(np.all(self.navigator.is_free(checks))):
            return None
        self.target = here
        return rest

    def _walk_route(self, distance: float) -> float | None:
        """Aim up to ``distance`` along the route; the length left beyond the aim, or None
        when the way is blocked.

        A steered person's route is their roadmap route from the point on it nearest them
        (:meth:`moved` keeps it so); they aim along the straight join from where they stand
        to the route a little ahead, then along the route.
        """
        assert self._route is not None
        if not self.steered:
            rest = self._walk(self._route, distance)
            if rest is not None:
                self._route = rest
            return None if rest is None else polyline_length(rest)
        _, ahead = advance(self._route, _LOOKAHEAD)
        path = np.vstack([self.xy, ahead])
        rest = self._walk(path, distance)
        return None if rest is None else polyline_length(rest)

    def _route_left(self) -> float:
        """How far the person still has to walk along the route (m)."""
        assert self._route is not None
        if not self.steered:
            return polyline_length(self._route)
        _, ahead = advance(self._route, _LOOKAHEAD)
        return polyline_length(np.vstack([self.xy, ahead]))

    def _follow_route(self, dt: float) -> bool:
        """Advance along the current route; True when it is finished."""
        left = self._walk_route(self.speed * dt)
        if left is None:
            self._stuck("the way ahead is blocked")
            return False
        finished = left < 1e-9 or self._stalled >= _STALL_SECONDS
        if finished:
            self._stalled = 0.0
        return finished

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
        if self._route is None and not self._plan(self._wander_goal(rng)):
            self.blocked = False  # an unreachable node: draw another next step
            return
        if self._follow_route(dt):
            self._route = None

    def _wander_goal(self, rng: np.random.Generator) -> np.ndarray:
        """The next place to wander to: one of the ``via`` points, else a roadmap node."""
        if not self.goals:
            return self.navigator.random_goal(rng)
        choices = [g for g in self.goals if np.linalg.norm(g - self.xy) > 1.0] or self.goals
        return choices[int(rng.integers(len(choices)))].copy()

    def _step_approach(self, dt: float, robot_xy: np.ndarray) -> None:
        if np.linalg.norm(robot_xy - self.xy) <= APPROACH_STOP:
            return
        if self._route is None or self.time - self._routed_at >= _REPLAN_PERIOD:
            self._routed_at = self.time
            if not self._plan(robot_xy):
                return
        self.blocked = False
        gap = self._route_left() - APPROACH_STOP
        if self._walk_route(min(self.speed * dt, max(gap, 0.0))) is None:
            self._stuck("the way to the robot is blocked")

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

    def intend(self, dt: float, robot_xy: np.ndarray, rng: np.random.Generator) -> None:
        """Decide this step's move (seeing the robot at ``robot_xy``): sets :attr:`target`.

        ``target`` is None when the person means to stand still (or has vanished). The
        person does not move; :meth:`moved` is told where they got to.

        Examples
        --------
        >>> bob = Person("bob", (0.0, 0.0), BehaviorSpec("walk_to", speed=1.0),
        ...              Navigator.open_floor(), goals=[np.array([3.0, 0.0])])
        >>> bob.intend(0.5, np.array([9.0, 9.0]), np.random.default_rng(0))
        >>> bob.target.tolist(), bob.xy.tolist()
        ([0.5, 0.0], [0.0, 0.0])
        """
        robot_xy = np.asarray(robot_xy, dtype=float).reshape(2)
        self.time = round(self.time + dt, 9)  # no drift: 10 x 0.1 s is 1.0 s
        self.target = None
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

    def aim_blocked(self) -> None:
        """The point aimed at is in a wall (a steered person was pushed round a corner):
        stand this step and take the roadmap from here to where the route was going.

        Examples
        --------
        >>> bob = Person("bob", (0.0, 0.0), BehaviorSpec("walk_to", speed=1.0),
        ...              Navigator.open_floor(), goals=[np.array([3.0, 0.0])], steered=True)
        >>> bob.intend(0.5, np.array([9.0, 9.0]), np.random.default_rng(0))
        >>> bob.aim_blocked(); bob.target is None
        True
        """
        self.target = None
        if self._route is not None:
            self._reroute()

    def moved(self, xy: np.ndarray, dt: float) -> None:
        """Where the person got to this step (steered by local motion): rejoin the route.

        Examples
        --------
        >>> bob = Person("bob", (0.0, 0.0), BehaviorSpec("walk_to", speed=1.0),
        ...              Navigator.open_floor(), goals=[np.array([3.0, 0.0])], steered=True)
        >>> bob.intend(0.5, np.array([9.0, 9.0]), np.random.default_rng(0))
        >>> bob.moved(np.array([0.4, 0.2]), 0.5)   # side-stepped someone
        >>> bob.xy.tolist(), bob.heading > 0
        ([0.4, 0.2], True)
        """
        xy = np.asarray(xy, dtype=float).reshape(2)
        hop = float(np.linalg.norm(xy - self.xy))
        if hop > 1e-9:
            self.heading = float(np.arctan2(xy[1] - self.xy[1], xy[0] - self.xy[0]))
        wanted = self.target is not None and np.linalg.norm(self.target - self.xy) > 1e-9
        # Progress is measured towards the walk's end, not as speed: someone circling a
        # spot another stands on (local motion slides them round) gets no nearer either.
        stalling = False
        if self.steered and wanted and self._route is not None:
            end = self._route[-1]
            progress = float(np.linalg.norm(self.xy - end) - np.linalg.norm(xy - end))
            stalling = progress < _STALL_SPEED * dt
        if stalling and self._route_left() < _STALL_NEAR:
            self._stalled += dt  # someone stands where they want to be
        else:
            self._stalled = 0.0
        self.xy = xy
        if self.steered and self._route is not None:
            route = _rejoin(self._route, xy)
            if route is None:  # pushed far off it: route again from here
                self._reroute()
            else:
                self._route = route

    def step(self, dt: float, robot_xy: np.ndarray, rng: np.random.Generator) -> None:
        """Advance the person by ``dt`` seconds, seeing the robot at ``robot_xy``.

        Without local motion the person walks straight to the point they aim at.

        Examples
        --------
        >>> bob = Person("bob", (0.0, 0.0), BehaviorSpec("stay", when_reached="follow_robot"),
        ...              Navigator.open_floor())
        >>> bob.step(0.1, np.array([1.0, 0.0]), np.random.default_rng(0))
        >>> bob.kind
        'follow_robot'
        """
        self.intend(dt, robot_xy, rng)
        if self.target is not None:
            self.moved(self.target, dt)


def _rejoin(route: np.ndarray, xy: np.ndarray) -> np.ndarray | None:
    """The route from the point on it nearest ``xy`` (None: ``xy`` is too far from it)."""
    ahead, walked = 1, 0.0
    while ahead < len(route) and walked < _REJOIN_REACH:
        walked += math.dist(route[ahead - 1], route[ahead])
        ahead += 1
    index, foot = project(route[:ahead], xy)
    if np.linalg.norm(foot - xy) > _OFF_ROUTE:
        return None
    return np.vstack([foot, route[index + 1 :]])
