"""The simulated robot: a disc of radius 0.3 m with a top speed of 1.2 m/s (docs/formats.md).

:meth:`Robot.achieve_state` is the paper's ``achieve_state`` (Alg. 2): it moves the robot
one fixed simulation step along a route, at up to its top speed, and never through
occupied space: the whole stretch it would cover this step is checked against the
inflated free mask (the cells where the robot's disc fits, ``Roadmap.is_free``); if any of
it is blocked the robot stays where it is and reports ``blocked``.

The robot remembers the route it was given. Passing the same route again (the controller
re-plans once a second but calls ``achieve_state`` every step) continues along it; a new
route is joined at the point nearest the robot.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from factorgraph_nl.sim.geometry import advance, polyline_length, project, samples_along

__all__ = ["ROBOT_RADIUS", "ROBOT_TOP_SPEED", "Move", "Robot"]

#: The robot's disc radius (m).
ROBOT_RADIUS = 0.3
#: The robot's top speed (m/s).
ROBOT_TOP_SPEED = 1.2
_CHECK_SPACING = 0.05  # m between collision checks along a step (half a Willow cell)


@dataclass(frozen=True)
class Move:
    """What one ``achieve_state`` step did.

    Examples
    --------
    >>> Move((1.0, 0.0), 0.12, blocked=False, arrived=True).arrived
    True
    """

    xy: tuple[float, float]
    moved: float
    blocked: bool
    arrived: bool


class Robot:
    """The robot's state and its motion along a route.

    Parameters
    ----------
    xy : (2,) array-like
        Start position (m).
    is_free : callable
        ``is_free(points (N, 2)) -> bool (N,)``: where the robot's disc fits; use
        ``roadmap.is_free``.
    top_speed : float
        m/s.
    heading : float
        Start heading (rad).

    Examples
    --------
    >>> robot = Robot((0.0, 0.0), lambda p: p[:, 0] < 5.0)   # a wall at x = 5
    >>> robot.achieve_state(np.array([[0.0, 0.0], [10.0, 0.0]]), 1.0).xy
    (1.2, 0.0)
    >>> for _ in range(4):
    ...     move = robot.achieve_state(np.array([[0.0, 0.0], [10.0, 0.0]]), 1.0)
    >>> move.blocked, robot.xy.round(6).tolist()
    (True, [4.8, 0.0])
    """

    def __init__(
        self,
        xy: np.ndarray | tuple[float, float],
        is_free: Callable[[np.ndarray], np.ndarray],
        *,
        top_speed: float = ROBOT_TOP_SPEED,
        heading: float = 0.0,
        radius: float = ROBOT_RADIUS,
    ) -> None:
        self.xy = np.asarray(xy, dtype=float).reshape(2).copy()
        self.is_free = is_free
        self.top_speed = float(top_speed)
        self.heading = float(heading)
        self.radius = float(radius)
        self.blocked = False
        self._given: np.ndarray | None = None
        self._remaining: np.ndarray | None = None

    def _join(self, route: np.ndarray) -> np.ndarray:
        index, foot = project(route, self.xy)
        return np.vstack([self.xy, foot, route[index + 1 :]])

    def achieve_state(
        self, target: np.ndarray | tuple[float, float] | None, dt: float, speed: float | None = None
    ) -> Move:
        """Move one step of ``dt`` seconds along ``target`` (a (K, 2) route or one (2,) point).

        ``None`` means stay. ``speed`` (m/s) is capped at the top speed.

        Examples
        --------
        >>> robot = Robot((0.0, 0.0), lambda p: np.ones(len(p), bool))
        >>> robot.achieve_state((0.5, 0.0), 1.0)
        Move(xy=(0.5, 0.0), moved=0.5, blocked=False, arrived=True)
        """
        if target is None:
            self._given = self._remaining = None
            return Move(self._xy(), 0.0, False, True)
        route = np.asarray(target, dtype=float).reshape(-1, 2)
        if self._given is None or not np.array_equal(route, self._given):
            self._given = route.copy()
            self._remaining = self._join(route)
        assert self._remaining is not None
        step = min(self.top_speed if speed is None else float(speed), self.top_speed) * dt
        here, rest = advance(self._remaining, step)
        covered = polyline_length(self._remaining) - polyline_length(rest)
        stretch = np.vstack([self._remaining[: len(self._remaining) - len(rest) + 1], here])
        checks = samples_along(stretch, _CHECK_SPACING)[1:]
        if len(checks) and not bool(np.all(self.is_free(checks))):
            self.blocked = True
            return Move(self._xy(), 0.0, True, False)
        if covered > 1e-9:
            self.heading = float(np.arctan2(*(here - self.xy)[::-1]))
        self.xy, self._remaining, self.blocked = here, rest, False
        return Move(self._xy(), covered, False, polyline_length(rest) < 1e-9)

    def _xy(self) -> tuple[float, float]:
        return (float(self.xy[0]), float(self.xy[1]))
