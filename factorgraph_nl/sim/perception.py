"""What the robot's sensors report about people: seen only in range and line of sight, noisy,
with drop-outs.

A scenario's ``perception: {range: 10, noise: 0.1, dropout: 0.05, dropout_seconds: 1,
seed: S}`` turns it on. Each step the robot sees a person when

- the person is within ``range`` m of the robot's centre,
- the straight line between their cells crosses no wall cell (IsVisible on the occupancy
  grid, :class:`~factorgraph_nl.world.visibility.Visibility`, :func:`sight_of`): a blob of
  occupied or unknown cells smaller than a person's body (:data:`SPECK_AREA`) does not
  count, since it cannot hide someone standing behind it (a laser map's unmapped specks, a
  table leg: on willow a 7-cell unknown speck hid a bystander from a robot 3 m away until
  it touched them), and
- the person's track is not in a drop-out. Drop-outs come and go as a two-state chain per
  person: a seen track is lost with a probability per step that makes it lost on a fraction
  ``dropout`` of the steps, and a lost one comes back after ``dropout_seconds`` on average.

A seen person is reported at their true position plus Gaussian noise of ``noise`` m (each
axis, independently each step). Everything random comes from one generator seeded with
``seed`` (default: the scenario's), drawn in the same order every step, so the same scenario
gives the same observations.

:class:`Sighting` is what the sensor reports each step; the simulation keeps them
(:meth:`~factorgraph_nl.sim.simulation.Simulation.sightings`,
:meth:`~factorgraph_nl.sim.simulation.Simulation.tracks`), hands the controller only what
was seen (:meth:`~factorgraph_nl.sim.simulation.Simulation.observe`: None for a person not
seen) and the trace records the names seen (``seen``).
"""

from __future__ import annotations

import weakref
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["SPECK_AREA", "Perception", "PerceptionSpec", "Sighting", "sight_of"]

#: m²: a blob of wall or unknown cells smaller than this cannot hide a person standing
#: behind it (a person's body is a disc of 0.15 m radius, 0.07 m², and stands far taller).
SPECK_AREA = 0.1

_SIGHTS: weakref.WeakKeyDictionary[Any, Any] = weakref.WeakKeyDictionary()


def sight_of(occupancy: Any) -> Any:
    """Line of sight for the people sensor on an occupancy map: its grid with every blob of
    non-free cells smaller than :data:`SPECK_AREA` cleared (kept per map).

    Examples
    --------
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> grid = np.zeros((10, 10), dtype=np.int8); grid[5, 5] = -1   # one unknown cell
    >>> grid[:, 8] = 100                                             # and a wall
    >>> sight = sight_of(OccupancyMap.from_array(grid, resolution=0.1))
    >>> sight.is_visible(np.array([[0.55, 0.55]]), np.array([[0.75, 0.75]])).tolist()
    [True]
    >>> sight.is_visible(np.array([[0.55, 0.55]]), np.array([[0.95, 0.55]])).tolist()
    [False]
    """
    found = _SIGHTS.get(occupancy)
    if found is not None:
        return found
    from scipy import ndimage

    from factorgraph_nl.world.maps import OccupancyMap
    from factorgraph_nl.world.visibility import Visibility

    grid = np.asarray(occupancy.grid)
    blocked = grid != 0
    labels, count = ndimage.label(blocked, structure=np.ones((3, 3), dtype=bool))
    sizes = np.bincount(labels.ravel(), minlength=count + 1)
    small = sizes * occupancy.resolution**2 < SPECK_AREA
    small[0] = False
    cleared = np.where(small[labels], 0, grid).astype(grid.dtype)
    found = Visibility(
        OccupancyMap.from_array(
            cleared, resolution=occupancy.resolution, origin=tuple(occupancy.origin)
        )
    )
    _SIGHTS[occupancy] = found
    return found


@dataclass(frozen=True)
class PerceptionSpec:
    """A scenario's ``perception:`` (lengths in m, times in s).

    Examples
    --------
    >>> PerceptionSpec().range, PerceptionSpec().noise
    (10.0, 0.1)
    """

    range: float = 10.0
    noise: float = 0.1
    dropout: float = 0.0
    dropout_seconds: float = 1.0
    seed: int | None = None


@dataclass(frozen=True)
class Sighting:
    """What the robot knows at time ``t``: its own position and the people it sees.

    ``people`` maps the name of each person seen to their measured (x, y); a person not in
    it was not seen this step.

    Examples
    --------
    >>> obs = Sighting(0.5, (1.0, 2.0), {"bob": (3.0, 2.1)})
    >>> obs.seen
    ('bob',)
    """

    t: float
    robot: tuple[float, float]
    people: Mapping[str, tuple[float, float]] = field(default_factory=dict)

    @property
    def seen(self) -> tuple[str, ...]:
        """The names of the people seen, sorted.

        Examples
        --------
        >>> Sighting(0.0, (0.0, 0.0), {"zoe": (1.0, 1.0), "al": (2.0, 2.0)}).seen
        ('al', 'zoe')
        """
        return tuple(sorted(self.people))


class Perception:
    """The robot's people sensor for one run.

    Parameters
    ----------
    spec : PerceptionSpec
    visibility : Visibility or None
        Line of sight on the map (None: an open floor where everyone is in sight).
    dt : float
        The simulation step (s), for the drop-out chain.
    seed : int
        Used when ``spec.seed`` is None.

    Examples
    --------
    >>> sensor = Perception(PerceptionSpec(range=5.0, noise=0.0), None, dt=0.1)
    >>> sensor.observe(0.0, (0.0, 0.0), {"near": (3.0, 0.0), "far": (8.0, 0.0)}).people
    {'near': (3.0, 0.0)}
    """

    def __init__(self, spec: PerceptionSpec, visibility: Any, *, dt: float, seed: int = 0) -> None:
        self.spec = spec
        self.visibility = visibility
        self._rng = np.random.default_rng(spec.seed if spec.seed is not None else seed)
        lost = min(max(spec.dropout, 0.0), 0.99)
        self._regain = min(1.0, dt / max(spec.dropout_seconds, dt))
        # stationary share lost = p_lose / (p_lose + p_regain) = dropout
        self._lose = 0.0 if lost == 0 else min(1.0, self._regain * lost / (1.0 - lost))
        self._lost: dict[str, bool] = {}

    def observe(
        self,
        t: float,
        robot_xy: Any,
        people: Mapping[str, Any],
    ) -> Sighting:
        """What the sensor reports with the robot at ``robot_xy`` and people at ``people``
        (name -> true (x, y); leave out anyone absent).

        Examples
        --------
        >>> import numpy as np
        >>> from factorgraph_nl.world.maps import OccupancyMap
        >>> from factorgraph_nl.world.visibility import Visibility
        >>> grid = np.zeros((10, 10), dtype=np.int8); grid[:, 5] = 100   # a wall at x = 5
        >>> walls = Visibility(OccupancyMap.from_array(grid, resolution=1.0))
        >>> sensor = Perception(PerceptionSpec(noise=0.0), walls, dt=0.1)
        >>> sensor.observe(0.0, (1.5, 1.5), {"here": (3.5, 1.5), "behind": (7.5, 1.5)}).seen
        ('here',)
        """
        robot = np.asarray(robot_xy, dtype=float).reshape(2)
        names = sorted(people)
        xy = np.array([np.asarray(people[n], dtype=float).reshape(2) for n in names])
        xy = xy.reshape(-1, 2)
        # the same draws every step, whoever is seen: the run stays reproducible
        noise = self._rng.normal(0.0, 1.0, size=(len(names), 2)) * self.spec.noise
        flips = self._rng.random(len(names))
        if len(names):
            in_range = np.linalg.norm(xy - robot, axis=1) <= self.spec.range
            in_sight = in_range.copy()
            if self.visibility is not None and in_range.any():
                pairs = np.broadcast_to(robot, (int(in_range.sum()), 2))
                in_sight[in_range] = self.visibility.is_visible(xy[in_range], pairs)
        seen = {}
        for i, name in enumerate(names):
            lost = self._lost.get(name, False)
            lost = (flips[i] >= self._regain) if lost else (flips[i] < self._lose)
            self._lost[name] = bool(lost)
            if in_sight[i] and not lost:
                x, y = xy[i] + noise[i]
                seen[name] = (float(x), float(y))
        return Sighting(float(t), (float(robot[0]), float(robot[1])), seen)
