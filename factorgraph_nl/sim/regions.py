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
        """Wrap a :class:`~factorgraph_nl.world.places.Place` (or anything shaped like one)."""
        if isinstance(place, Region):
            return place
        return cls(name=str(getattr(place, "name", "place")), place=place)

    @classmethod
    def disc(cls, name: str, center: Any, radius: float) -> Region:
        """A fixed disc (an object outside every place)."""
        return cls(name=name, center=np.asarray(center, dtype=float).reshape(2), radius=radius)

    @classmethod
    def moving(cls, name: str, centers: np.ndarray, radius: float) -> Region:
        """A disc that moves with a person's track (NaN where the person is absent)."""
        return cls(name=name, centers=np.asarray(centers, dtype=float), radius=radius)

    @property
    def is_person(self) -> bool:
        """Whether the region follows a person's track."""
        return self.centers is not None

    def centre(self, track: np.ndarray) -> np.ndarray:
        """The region's centre at each step of ``track``, shape (T, 2)."""
        count = len(track)
        if self.centers is not None:
            return self.centers[:count]
        if self.center is not None:
            return np.broadcast_to(self.center, (count, 2))
        return np.broadcast_to(np.asarray(self.place.centroid, dtype=float), (count, 2))

    def distance(self, track: np.ndarray) -> np.ndarray:
        """Distance (m) from each position of ``track`` to the region; 0 inside, inf if absent."""
        track = np.asarray(track, dtype=float).reshape(-1, 2)
        if self.place is not None:
            return np.asarray(self.place.distance(track), dtype=float).reshape(-1)
        gap = np.linalg.norm(track - self.centre(track), axis=1) - self.radius
        return np.where(np.isnan(gap), np.inf, np.maximum(gap, 0.0))

    def inside(self, track: np.ndarray) -> np.ndarray:
        """Whether each position of ``track`` is inside the region."""
        track = np.asarray(track, dtype=float).reshape(-1, 2)
        if self.place is not None:
            return np.asarray(self.place.contains(track), dtype=bool).reshape(-1)
        return self.distance(track) <= 0.0

    def centre_distance(self, track: np.ndarray) -> np.ndarray:
        """Distance (m) from each position of ``track`` to the region's centre (inf if absent)."""
        track = np.asarray(track, dtype=float).reshape(-1, 2)
        gap = np.linalg.norm(track - self.centre(track), axis=1)
        return np.where(np.isnan(gap), np.inf, gap)
