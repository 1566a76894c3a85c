"""The hand-labelled semantic map: named places (polygons or discs) and detected objects.

File format (docs/formats.md, schema ``factorgraph_nl/places@1``)::

    schema: factorgraph_nl/places@1
    places:
      - name: kitchen                 # lower case; how commands refer to it
        aliases: [break room]
        polygon: [[x, y], ...]        # or: center: [x, y] and radius: r
    objects:
      - class: refrigerator
        xy: [x, y]

Every problem is reported as one :class:`~factorgraph_nl.errors.PlacesError` line naming the
place or object, the bad value and the fix. Whether a place holds reachable free space needs the
roadmap, so :func:`factorgraph_nl.world.load_world` checks that.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from factorgraph_nl.errors import UnknownNameError

__all__ = [
    "SCHEMA",
    "Place",
    "Places",
    "SceneObject",
    "builtin_places_path",
    "normalise_name",
    "place_named_in",
]

SCHEMA = "factorgraph_nl/places@1"
_DISC_SIDES = 32
_PLACE_KEYS = ("name", "aliases", "polygon", "center", "radius")
_OBJECT_KEYS = ("class", "xy", "name")
_BUILTIN_ROOT = Path(__file__).resolve().parent.parent / "data" / "maps"


def normalise_name(text: str) -> str:
    """How names are compared: lower case, single spaces, no leading article.

    Examples
    --------
    >>> normalise_name("  The  Men's Restroom ")
    "men's restroom"
    """
    words = re.sub(r"\s+", " ", str(text).strip().lower())
    return re.sub(r"^(the|a|an) ", "", words)


def _inside_polygon(polygon: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Even-odd rule, vectorised over points and edges."""
    x, y = xy[..., 0, None], xy[..., 1, None]
    x0, y0 = polygon[:, 0], polygon[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    straddles = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return np.count_nonzero(straddles & (x < x_cross), axis=-1) % 2 == 1


def _distance_to_edges(polygon: np.ndarray, xy: np.ndarray) -> np.ndarray:
    start = polygon
    edge = np.roll(polygon, -1, axis=0) - polygon
    rel = xy[..., None, :] - start
    t = np.clip(np.sum(rel * edge, axis=-1) / np.sum(edge * edge, axis=-1), 0.0, 1.0)
    nearest = start + t[..., None] * edge
    return np.min(np.linalg.norm(xy[..., None, :] - nearest, axis=-1), axis=-1)


@dataclass(frozen=True, eq=False)
class Place:
    """A named region: a simple polygon, or a disc (kept also as a 32-gon).

    Examples
    --------
    >>> square = Place.from_polygon("kitchen", [[0, 0], [4, 0], [4, 2], [0, 2]], ("break room",))
    >>> square.centroid.tolist(), square.contains(np.array([[1, 1], [5, 1]])).tolist()
    ([2.0, 1.0], [True, False])
    >>> square.distance(np.array([[1.0, 1.0], [7.0, 6.0]])).tolist()
    [0.0, 5.0]
    >>> disc = Place.from_disc("lobby", (10.0, 10.0), 2.0)
    >>> disc.polygon.shape, disc.contains(np.array([11.9, 10.0])).item()
    ((32, 2), True)
    """

    name: str
    aliases: tuple[str, ...]
    polygon: np.ndarray
    centroid: np.ndarray
    center: np.ndarray | None = None
    radius: float | None = None

    @classmethod
    def from_polygon(
        cls, name: str, vertices: Sequence[Sequence[float]], aliases: Sequence[str] = ()
    ) -> Place:
        """A polygon place; the centroid is the area centroid.

        Examples
        --------
        >>> Place.from_polygon("hall", [[0, 0], [2, 0], [0, 2]]).centroid.round(3).tolist()
        [0.667, 0.667]
        """
        polygon = np.asarray(vertices, dtype=np.float64).reshape(-1, 2)
        x, y = polygon[:, 0], polygon[:, 1]
        cross = x * np.roll(y, -1) - np.roll(x, -1) * y
        area = cross.sum() / 2.0
        if abs(area) > 1e-12:
            cx = np.sum((x + np.roll(x, -1)) * cross) / (6.0 * area)
            cy = np.sum((y + np.roll(y, -1)) * cross) / (6.0 * area)
            centroid = np.array([cx, cy])
        else:
            centroid = polygon.mean(axis=0)
        polygon.setflags(write=False)
        centroid.setflags(write=False)
        return cls(name=name, aliases=tuple(aliases), polygon=polygon, centroid=centroid)

    @classmethod
    def from_disc(
        cls, name: str, center: Sequence[float], radius: float, aliases: Sequence[str] = ()
    ) -> Place:
        """A disc place (``contains`` and ``distance`` use the exact disc).

        Examples
        --------
        >>> Place.from_disc("elevators", (1.0, 2.0), 0.5).radius
        0.5
        """
        centre = np.asarray(center, dtype=np.float64).reshape(2)
        angles = np.arange(_DISC_SIDES) * (2 * math.pi / _DISC_SIDES)
        polygon = centre + float(radius) * np.stack([np.cos(angles), np.sin(angles)], axis=1)
        for array in (centre, polygon):
            array.setflags(write=False)
        return cls(
            name=name,
            aliases=tuple(aliases),
            polygon=polygon,
            centroid=centre,
            center=centre,
            radius=float(radius),
        )

    @property
    def names(self) -> tuple[str, ...]:
        """The name followed by the aliases.

        Examples
        --------
        >>> Place.from_disc("lobby", (0, 0), 1.0, ("exit",)).names
        ('lobby', 'exit')
        """
        return (self.name, *self.aliases)

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """Whether each point (..., 2) lies inside the place.

        Examples
        --------
        >>> Place.from_disc("lobby", (0, 0), 1.0).contains(np.array([[0.5, 0.5], [1, 1]])).tolist()
        [True, False]
        """
        xy = np.asarray(xy, dtype=np.float64)
        if self.center is not None and self.radius is not None:
            return np.linalg.norm(xy - self.center, axis=-1) <= self.radius
        return _inside_polygon(self.polygon, xy)

    def distance(self, xy: np.ndarray) -> np.ndarray:
        """Distance (m) from each point to the place: 0 inside, else to the boundary.

        Examples
        --------
        >>> Place.from_disc("lobby", (0, 0), 1.0).distance(np.array([3.0, 4.0])).item()
        4.0
        """
        xy = np.asarray(xy, dtype=np.float64)
        if self.center is not None and self.radius is not None:
            return np.maximum(np.linalg.norm(xy - self.center, axis=-1) - self.radius, 0.0)
        outside = _distance_to_edges(self.polygon, xy)
        return np.where(_inside_polygon(self.polygon, xy), 0.0, outside)


@dataclass(frozen=True)
class SceneObject:
    """A detected object: a numbered name ("refrigerator 1"), its class and position (m).

    Examples
    --------
    >>> SceneObject("sink 2", "sink", np.array([1.0, 2.0])).class_name
    'sink'
    """

    name: str
    class_name: str
    xy: np.ndarray = field(compare=False)


@dataclass(frozen=True, eq=False)
class Places:
    """All places and objects of one map.

    Examples
    --------
    >>> places = Places((Place.from_disc("lobby", (0, 0), 1.0, ("exit",)),), (), "")
    >>> places.place("The Exit").name, places.names()
    ('lobby', ['lobby'])
    >>> len(Places.empty())
    0
    """

    places: tuple[Place, ...]
    objects: tuple[SceneObject, ...]
    source: str

    @classmethod
    def empty(cls, source: str = "") -> Places:
        """No places and no objects (a map without a places file).

        Examples
        --------
        >>> Places.empty().names()
        []
        """
        return cls(places=(), objects=(), source=source)

    def __len__(self) -> int:
        return len(self.places)

    def names(self) -> list[str]:
        """Place names (not aliases), in file order.

        Examples
        --------
        >>> two = (Place.from_disc("b", (0, 0), 1.0), Place.from_disc("a", (5, 5), 1.0))
        >>> Places(two, (), "").names()
        ['b', 'a']
        """
        return [place.name for place in self.places]

    def place(self, name_or_alias: str) -> Place:
        """The place called ``name_or_alias`` (case-insensitive; "the" is ignored).

        Examples
        --------
        >>> places = Places((Place.from_disc("lobby", (0, 0), 1.0),), (), "")
        >>> places.place("kitchen")
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.UnknownNameError: unknown place 'kitchen'; valid choices: lobby; ...
        """
        from factorgraph_nl.world.naming import suggestion_text

        wanted = normalise_name(name_or_alias)
        for place in self.places:
            if wanted in place.names:
                return place
        aliases = [n for place in self.places for n in place.names]
        raise UnknownNameError(
            "unknown place",
            value=name_or_alias,
            choices=self.names(),
            fix=suggestion_text(name_or_alias, aliases)
            + "use a place name or alias from the places file",
            source=self.source or None,
        )

    def referable_names(self) -> list[str]:
        """Every name a command may use: place names, aliases, object classes and names.

        Examples
        --------
        >>> fridge = SceneObject("refrigerator 1", "refrigerator", np.zeros(2))
        >>> places = Places((Place.from_disc("lobby", (0, 0), 1.0, ("exit",)),), (fridge,), "")
        >>> places.referable_names()
        ['lobby', 'exit', 'refrigerator', 'refrigerator 1']
        """
        names = [n for place in self.places for n in place.names]
        names += self.object_classes() + [thing.name for thing in self.objects]
        return list(dict.fromkeys(names))

    def object(self, name: str) -> SceneObject:
        """The object called ``name`` ("refrigerator 1").

        Examples
        --------
        >>> sink = SceneObject("sink 1", "sink", np.zeros(2))
        >>> Places((), (sink,), "").object("Sink 1").xy.tolist()
        [0.0, 0.0]
        """
        wanted = normalise_name(name)
        for thing in self.objects:
            if thing.name == wanted:
                return thing
        raise UnknownNameError(
            "unknown object",
            value=name,
            choices=[thing.name for thing in self.objects],
            fix="use an object name from the places file (class and number, e.g. 'sink 1')",
            source=self.source or None,
        )

    def containing(self, xy: np.ndarray) -> list[Place]:
        """The places that contain the point ``xy`` (2,), in file order.

        Examples
        --------
        >>> places = Places((Place.from_disc("lobby", (0, 0), 1.0),), (), "")
        >>> [p.name for p in places.containing(np.array([0.5, 0.0]))]
        ['lobby']
        """
        point = np.asarray(xy, dtype=np.float64).reshape(2)
        return [place for place in self.places if bool(place.contains(point))]

    def object_classes(self) -> list[str]:
        """The distinct object classes, sorted.

        Examples
        --------
        >>> Places((), (SceneObject("sink 1", "sink", np.zeros(2)),), "").object_classes()
        ['sink']
        """
        return sorted({thing.class_name for thing in self.objects})


def builtin_places_path(map_name: str) -> Path:
    """The places file shipped for a built-in map (it may not exist).

    Examples
    --------
    >>> builtin_places_path("willow").name
    'willow.places.yaml'
    """
    return _BUILTIN_ROOT / map_name / f"{map_name}.places.yaml"


def place_named_in(world: Any, phrase: str | None) -> Place | None:
    """The place of ``world`` whose name (or an alias) the phrase contains (the longest
    such name: "the kitchen door" is the kitchen), or None ("turn left at the kitchen").

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> place_named_in(corridor_world(), "the kitchen door").name
    'kitchen'
    >>> place_named_in(corridor_world(), "the dry erase board") is None
    True
    """
    places = getattr(world, "places", None)
    if places is None or not phrase:
        return None
    text = " ".join(phrase.lower().split())
    best = None
    for place in places.places:
        for name in place.names:
            if name.lower() in text and (best is None or len(name) > best[0]):
                best = (len(name), place)
    return None if best is None else best[1]
