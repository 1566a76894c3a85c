"""Landmarks as the judge sees them: something with an inside, a distance and a centre over time.

A place is fixed; an object outside every place is a disc around it; a person is a disc
around their position at each step. :class:`Region` gives, for a robot track of T steps,
whether each position is inside, how far it is from the region (0 inside) and the region's
centre at each step, so every judging rule is a few vectorised comparisons. A person who is
absent (vanished, NaN) is infinitely far away and contains nothing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Region"]


@dataclass(frozen=True, eq=False)
class Region:
    """A landmark region: a place-like object (``contains``, ``distance``, ``centroid``),
    or a disc of ``radius`` around fixed ``center`` or around a track ``centers`` (T, 2).

    Examples
    --------
    >>> disc = Region.disc("table", (0.0, 0.0), 1.0)
    >>> track = np.array([[0.5, 0.0], [3.0, 0.0]])
    >>> disc.inside(track).tolist(), disc.distance(track).tolist()
    ([True, False], [0.0, 2.0])
    >>> person = Region.moving("bob", np.array([[0.0, 0.0], [np.nan, np.nan]]), 1.5)
    >>> person.distance(track).tolist()
    [0.0, inf]
    """

    name: str
    place: Any = None
    center: np.ndarray | None = None
    centers: np.ndarray | None = None
    radius: float = 0.0

    @classmethod
    def of_place(cls, place: Any) -> Region:
        """Wrap a :class:`~factorgraph_nl.world.places.Place` (or anything shaped like one).

        Examples
        --------
        >>> from factorgraph_nl.world.places import Place
        >>> room = Region.of_place(Place.from_disc("lobby", (0.0, 0.0), 2.0))
        >>> room.name, room.inside(np.array([[1.0, 0.0]])).tolist()
        ('lobby', [True])
        """
        if isinstance(place, Region):
            return place
        return cls(name=str(getattr(place, "name", "place")), place=place)

    @classmethod
    def disc(cls, name: str, center: Any, radius: float) -> Region:
        """A fixed disc (an object outside every place).

        Examples
        --------
        >>> Region.disc("plant", (1.0, 1.0), 1.5).radius
        1.5
        """
        return cls(name=name, center=np.asarray(center, dtype=float).reshape(2), radius=radius)

    @classmethod
    def moving(cls, name: str, centers: np.ndarray, radius: float) -> Region:
        """A disc that moves with a person's track (NaN where the person is absent).

        Examples
        --------
        >>> Region.moving("bob", np.zeros((3, 2)), 1.5).is_person
        True
        """
        return cls(name=name, centers=np.asarray(centers, dtype=float), radius=radius)

    def from_step(self, start: int) -> Region:
        """The region as seen from step ``start`` on (a person's track is cut; others as is).

        Examples
        --------
        >>> track = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
        >>> Region.moving("bob", track, 1.5).from_step(1).centre(np.zeros((2, 2))).tolist()
        [[1.0, 0.0], [2.0, 0.0]]
        """
        if self.centers is None:
            return self
        return Region.moving(self.name, self.centers[start:], self.radius)

    @property
    def width(self) -> float:
        """The region's narrower side (m): of a place's bounding box, or a disc's diameter.

        Examples
        --------
        >>> from factorgraph_nl.world.places import Place
        >>> Region.of_place(Place.from_polygon("hall", [[0, 0], [8, 0], [8, 2], [0, 2]])).width
        2.0
        >>> Region.disc("plant", (0.0, 0.0), 0.5).width
        1.0
        """
        polygon = getattr(self.place, "polygon", None)
        if polygon is None:
            return 2.0 * float(self.radius)
        span = np.ptp(np.asarray(polygon, dtype=float).reshape(-1, 2), axis=0)
        return float(span.min())

    @property
    def is_person(self) -> bool:
        """Whether the region follows a person's track.

        Examples
        --------
        >>> Region.disc("plant", (0.0, 0.0), 1.0).is_person
        False
        """
        return self.centers is not None

    def centre(self, track: np.ndarray) -> np.ndarray:
        """The region's centre at each step of ``track``, shape (T, 2).

        Examples
        --------
        >>> Region.disc("plant", (1.0, 2.0), 1.0).centre(np.zeros((2, 2))).tolist()
        [[1.0, 2.0], [1.0, 2.0]]
        """
        count = len(track)
        if self.centers is not None:
            return self.centers[:count]
        if self.center is not None:
            return np.broadcast_to(self.center, (count, 2))
        return np.broadcast_to(np.asarray(self.place.centroid, dtype=float), (count, 2))

    def distance(self, track: np.ndarray) -> np.ndarray:
        """Distance (m) from each position of ``track`` to the region; 0 inside, inf if absent.

        Examples
        --------
        >>> Region.disc("plant", (0.0, 0.0), 1.0).distance(np.array([[3.0, 0.0]])).tolist()
        [2.0]
        """
        track = np.asarray(track, dtype=float).reshape(-1, 2)
        if self.place is not None:
            return np.asarray(self.place.distance(track), dtype=float).reshape(-1)
        gap = np.linalg.norm(track - self.centre(track), axis=1) - self.radius
        return np.where(np.isnan(gap), np.inf, np.maximum(gap, 0.0))

    def inside(self, track: np.ndarray) -> np.ndarray:
        """Whether each position of ``track`` is inside the region.

        Examples
        --------
        >>> Region.disc("plant", (0.0, 0.0), 1.0).inside(np.array([[0.5, 0.0]])).tolist()
        [True]
        """
        track = np.asarray(track, dtype=float).reshape(-1, 2)
        if self.place is not None:
            return np.asarray(self.place.contains(track), dtype=bool).reshape(-1)
        return self.distance(track) <= 0.0

    def centre_distance(self, track: np.ndarray) -> np.ndarray:
        """Distance (m) from each position of ``track`` to the region's centre (inf if absent).

        Examples
        --------
        >>> Region.disc("plant", (0.0, 0.0), 1.0).centre_distance(np.array([[3.0, 4.0]])).tolist()
        [5.0]
        """
        track = np.asarray(track, dtype=float).reshape(-1, 2)
        gap = np.linalg.norm(track - self.centre(track), axis=1)
        return np.where(np.isnan(gap), np.inf, gap)
